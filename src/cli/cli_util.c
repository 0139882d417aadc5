/*
 * cli_util.c — what the subcommands share: integer option values with their range.
 * SPDX-License-Identifier: GPL-3.0-or-later
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli.h"

int ve_cli_parse_long(const char *prog, const char *opt, const char *s, long lo, long hi,
                      long *out)
{
    char *end = NULL;
    errno = 0;
    const long v = strtol(s, &end, 10);
    if (errno || end == s || *end || v < lo || v > hi) {
        fprintf(stderr, "%s: %s '%s': expected an integer in [%ld, %ld]\n", prog, opt, s, lo,
                hi);
        return -1;
    }
    *out = v;
    return 0;
}
