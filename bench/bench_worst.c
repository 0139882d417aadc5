/*
 * bench_worst.c — evidence for the worst-case search (docs/worst.md): on a 2-3
 * parameter problem of the real model, an exhaustive grid gives the reference optimum
 * J*; each algorithm then runs SEEDS independent seeded starts with a budget of FRAC of
 * the grid's evaluations, and we count the starts that reach J* + 1% |J*| and the median
 * number of evaluations they needed (the falsification tools' way of reporting, beside
 * uniform random search at the same budget).
 *
 *   build-worst/bench_worst [FILE [GRID_N [SEEDS [FRAC [THREADS]]]]]
 *
 * FILE (default sweeps/worst/bench-aileron-tilt.yaml) must have one discrete
 * combination and 2 or 3 continuous axes. Not a test (takes minutes).
 * SPDX-License-Identifier: GPL-3.0-or-later
 */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vtolesc/vtolesc.h"
#include "vtolesc/worst.h"

static int cmp_long(const void *a, const void *b)
{
    const long x = *(const long *)a, y = *(const long *)b;
    return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
    const char *file = argc > 1 ? argv[1]
                                : VTOLESC_SOURCE_DIR "/sweeps/worst/bench-aileron-tilt.yaml";
    const int gn = argc > 2 ? atoi(argv[2]) : 61;
    const int seeds = argc > 3 ? atoi(argv[3]) : 10;
    const double frac = argc > 4 ? atof(argv[4]) : 0.05;
    const int threads = argc > 5 ? atoi(argv[5]) : omp_get_max_threads();
    ve_error err;
    ve_error_clear(&err);
    ve_worst *w = NULL;
    if (ve_worst_load(file, &w, &err) != VE_OK) {
        fprintf(stderr, "bench_worst: %s\n", err.msg);
        return 2;
    }
    const ve_sweep *sw = ve_worst_sweep(w);
    const int n = ve_worst_ncontinuous(w), na = ve_sweep_naxes(sw);
    if (ve_worst_ncombinations(w) != 1 || n < 2 || n > 3) {
        fprintf(stderr, "bench_worst: %s: need 1 combination and 2-3 continuous axes\n", file);
        return 2;
    }
    int cont[3], k = 0;
    for (int i = 0; i < na; ++i) {
        const ve_sweep_axis *a = ve_sweep_axis_at(sw, i);
        if (!(a->grid || a->kind == VE_AXIS_CHOICE))
            cont[k++] = i;
    }
    long ng = 1;
    for (int j = 0; j < n; ++j)
        ng *= gn;
    double *gJ = malloc((size_t)ng * sizeof *gJ);
    int *gst = malloc((size_t)ng * sizeof *gst);
    const double t0 = omp_get_wtime();
#pragma omp parallel num_threads(threads)
    {
        ve_error e;
        ve_runner *r = ve_runner_create(&e);
#pragma omp for schedule(dynamic, 16)
        for (long g = 0; g < ng; ++g) {
            double v[VE_SWEEP_MAX_AXES] = {0};
            long rest = g;
            for (int j = n - 1; j >= 0; --j) {
                const ve_sweep_axis *a = ve_sweep_axis_at(sw, cont[j]);
                const long q = rest % gn;
                rest /= gn;
                v[cont[j]] = a->lo + (a->hi - a->lo) * (double)q / (double)(gn - 1);
            }
            ve_worst_point p;
            ve_worst_evaluate(w, r, v, &p, NULL, &e);
            gJ[g] = p.J;
            gst[g] = p.status;
        }
        ve_runner_free(r);
    }
    const double tgrid = omp_get_wtime() - t0;
    long gbest = -1, nfeas = 0;
    for (long g = 0; g < ng; ++g)
        if (ve_worst_feasible(gst[g])) {
            nfeas++;
            if (gbest < 0 || gJ[g] < gJ[gbest])
                gbest = g;
        }
    if (gbest < 0) {
        fprintf(stderr, "bench_worst: no feasible grid point\n");
        return 1;
    }
    const double Jstar = gJ[gbest], thr = Jstar + 0.01 * fabs(Jstar);
    const long budget = (long)floor(frac * (double)ng);
    printf("problem %s: %d continuous axes, grid %d^%d = %ld runs (%ld feasible) in %.1f s "
           "(%.2f ms/run/thread)\n", file, n, gn, n, ng, nfeas, tgrid,
           1e3 * tgrid * threads / (double)ng);
    printf("grid optimum J* = %.10g at", Jstar);
    {
        long rest = gbest;
        double v[3];
        for (int j = n - 1; j >= 0; --j) {
            const ve_sweep_axis *a = ve_sweep_axis_at(sw, cont[j]);
            const long q = rest % gn;
            rest /= gn;
            v[j] = a->lo + (a->hi - a->lo) * (double)q / (double)(gn - 1);
        }
        for (int j = 0; j < n; ++j)
            printf(" %s=%.6g", ve_sweep_axis_at(sw, cont[j])->name, v[j]);
    }
    long within = 0;
    for (long g = 0; g < ng; ++g)
        within += ve_worst_feasible(gst[g]) && gJ[g] <= thr;
    printf("\ngrid points within 1%%: %ld of %ld (%.2f %%: uniform sampling's hit rate)\n",
           within, ng, 100.0 * (double)within / (double)ng);
    printf("budget per start: %ld evaluations (%.0f %% of the grid); %d seeded starts\n\n",
           budget, 100 * frac, seeds);
    printf("| algorithm | local | successes (of %d) | median evals to 1 %% | median best J | "
           "time |\n|---|---|---|---|---|---|\n", seeds);
    static const struct {
        ve_worst_algorithm a;
        ve_worst_local l;
        double lf;
        const char *an, *ln;
    } cfg[] = {
        {VE_WA_MLSL_LDS, VE_WL_SBPLX, 0.3, "**mlsl_lds** (default)", "sbplx"},
        {VE_WA_MLSL_LDS, VE_WL_NONE, 0.0, "mlsl_lds", "none"},
        {VE_WA_CRS2, VE_WL_SBPLX, 0.3, "crs2", "sbplx"},
        {VE_WA_CRS2, VE_WL_NONE, 0.0, "crs2", "none"},
        {VE_WA_DIRECT_L, VE_WL_SBPLX, 0.3, "direct_l", "sbplx"},
        {VE_WA_DIRECT_L_RAND, VE_WL_SBPLX, 0.3, "direct_l_rand", "sbplx"},
        {VE_WA_ISRES, VE_WL_SBPLX, 0.3, "isres", "sbplx"},
        {VE_WA_RANDOM, VE_WL_NONE, 0.0, "random", "none"},
    };
    for (size_t q = 0; q < sizeof cfg / sizeof cfg[0]; ++q) {
        ve_worst_search *s = ve_worst_search_of(w);
        s->algorithm = cfg[q].a;
        s->local = cfg[q].l;
        s->local_fraction = cfg[q].lf;
        s->starts = seeds;
        s->maxeval = budget;
        s->has_stop_value = 0;
        ve_worst_opts o;
        ve_worst_opts_init(&o);
        o.threads = threads;
        o.has_seed = 1;
        o.seed = 20261213;
        ve_worst_result *res = NULL;
        const double t1 = omp_get_wtime();
        if (ve_worst_run(w, &o, &res, &err) != VE_OK) {
            fprintf(stderr, "bench_worst: %s\n", err.msg);
            return 1;
        }
        const double ts = omp_get_wtime() - t1;
        long hits[1024], nh = 0;
        double bestJ[1024];
        for (int st = 0; st < seeds && st < 1024; ++st) {
            long m = 0;
            const ve_worst_point *h = ve_worst_history_of(res, 0, st, &m);
            long first = -1;
            bestJ[st] = HUGE_VAL;
            for (long e = 0; e < m; ++e) {
                if (!ve_worst_feasible(h[e].status))
                    continue;
                bestJ[st] = fmin(bestJ[st], h[e].J);
                if (first < 0 && h[e].J <= thr)
                    first = e + 1;
            }
            if (first > 0)
                hits[nh++] = first;
        }
        qsort(hits, (size_t)nh, sizeof hits[0], cmp_long);
        double sorted[1024];
        memcpy(sorted, bestJ, sizeof(double) * (size_t)seeds);
        for (int a = 1; a < seeds; ++a)   /* insertion sort */
            for (int b = a; b > 0 && sorted[b] < sorted[b - 1]; --b) {
                const double tmp = sorted[b];
                sorted[b] = sorted[b - 1];
                sorted[b - 1] = tmp;
            }
        const double med = seeds % 2 ? sorted[seeds / 2]
                                     : 0.5 * (sorted[seeds / 2 - 1] + sorted[seeds / 2]);
        printf("| %s | %s | %ld | ", cfg[q].an, cfg[q].ln, nh);
        if (nh > 0)
            printf("%ld | ", nh % 2 ? hits[nh / 2] : (hits[nh / 2 - 1] + hits[nh / 2]) / 2);
        else
            printf("— | ");
        printf("%.6g | %.1f s |\n", med, ts);
        fflush(stdout);
        ve_worst_result_free(res);
    }
    free(gJ);
    free(gst);
    ve_worst_free(w);
    return 0;
}
