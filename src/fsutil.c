/*
 * fsutil.c — relative paths and mkdir -p (see vtolesc/fsutil.h).
 * SPDX-License-Identifier: GPL-3.0-or-later
 */
#define _POSIX_C_SOURCE 200809L

#include "vtolesc/fsutil.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#define FS_PATH 4096

int ve_path_relative_to(const char *file, const char *rel, char *out, size_t size)
{
    const char *slash = strrchr(file, '/');
    int w;
    if (rel[0] != '/' && slash)
        w = snprintf(out, size, "%.*s/%s", (int)(slash - file), file, rel);
    else
        w = snprintf(out, size, "%s", rel);
    return w >= 0 && (size_t)w < size ? 0 : -1;
}

int ve_make_dirs(const char *dir)
{
    char buf[FS_PATH];
    const size_t n = dir ? strlen(dir) : 0;
    if (n == 0 || n >= sizeof buf) {
        errno = n == 0 ? ENOENT : ENAMETOOLONG;
        return -1;
    }
    memcpy(buf, dir, n + 1);
    for (size_t i = 1; i <= n; ++i) {
        if (buf[i] != '/' && buf[i] != '\0')
            continue;
        const char c = buf[i];
        buf[i] = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST)
            return -1;
        buf[i] = c;
    }
    struct stat st;
    if (stat(dir, &st) != 0)
        return -1;
    if (!S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
}
