/*
 * vtolesc/fsutil.h — the little file-system help the output writers share (sweep
 * output, the CLI's output directories).
 * Invariants: no globals; errno is left as the failing call set it.
 * SPDX-License-Identifier: GPL-3.0-or-later
 */
#ifndef VTOLESC_FSUTIL_H
#define VTOLESC_FSUTIL_H

#ifdef __cplusplus
extern "C" {
#endif

/* mkdir -p: create dir and its missing parents (mode 0777 & ~umask). 0 when dir is a
 * directory afterwards, -1 with errno otherwise (ENAMETOOLONG beyond 4095 characters,
 * ENOTDIR when a component is a file). */
int ve_make_dirs(const char *dir);

#ifdef __cplusplus
}
#endif
#endif
