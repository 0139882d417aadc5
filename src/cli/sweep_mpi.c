/*
 * sweep_mpi.c — `mpirun -n K vtolesc sweep FILE ...`: the samples of one sweep spread
 * over K MPI ranks with dynamic distribution, producing exactly the bytes of one
 * process (built with -DVTOLESC_MPI=ON; the library stays MPI-free).
 *
 * Protocol (tags REQ, WORK, RESULT; int64 payloads):
 *   worker -> 0  REQ                     "give me a chunk" (one outstanding per worker,
 *                                         sent before computing the current one, so the
 *                                         next chunk is there when it finishes)
 *   0 -> worker  WORK {j, first, n}      chunk j = samples [first, first + n); n = 0: stop
 *   worker -> 0  RESULT {j, nfailed, len} + len bytes of rows (MPI_BYTE)
 * Rank 0 is the coordinator: its main thread answers requests, receives rows and hands
 * them to the ordered writer (ve_sweepout_put: appended in index order, fsync,
 * checkpoint); a second thread on rank 0 computes chunks from the same dispenser
 * (set VTOLESC_MPI_ROOT_COMPUTE=0 to keep rank 0 to coordination, e.g. with many
 * ranks). Chunks are handed out in index order and never more than `window` chunks
 * ahead of the first unwritten one, so the reorder buffer is bounded; a request that
 * would exceed it waits. Every rank loads the sweep itself and checks its resolved
 * hash against rank 0's. Only rank 0 touches the output directory and prints.
 * MPI threading: MPI_THREAD_FUNNELED (only main threads call MPI). The coordinator
 * polls (MPI_Iprobe, sleeping 50 us .. 1 ms while idle) instead of blocking, so it does
 * not spin a core (Open MPI's blocking receive busy-waits).
 * Every MPI return code is checked (MPI_Abort with a message on failure).
 * SPDX-License-Identifier: GPL-3.0-or-later
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <limits.h>
#include <mpi.h>
#include <omp.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "vtolesc/vtolesc.h"
#include "vtolesc/sweeprun.h"

enum { TAG_REQ = 11, TAG_WORK = 12, TAG_RESULT = 13 };
#define HDR_BYTES (3 * (int)sizeof(int64_t))

static void mpi_check(int rc, const char *what)
{
    if (rc == MPI_SUCCESS)
        return;
    char msg[MPI_MAX_ERROR_STRING];
    int len = 0;
    MPI_Error_string(rc, msg, &len);
    int rank = -1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    fprintf(stderr, "vtolesc sweep (rank %d): %s failed: %s\n", rank, what, msg);
    MPI_Abort(MPI_COMM_WORLD, VE_EXIT_FAIL);
}
#define MPI_OK(call) mpi_check((call), #call)

int ve_cli_mpi_launched(void)
{
    static const char *const vars[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK",
                                       "PMI_SIZE", "MPI_LOCALNRANKS", NULL};
    const char *force = getenv("VTOLESC_MPI");
    if (force && *force)
        return strcmp(force, "0") != 0;
    for (int i = 0; vars[i]; ++i) {
        const char *v = getenv(vars[i]);
        if (v && *v)
            return 1;
    }
    return 0;
}

static void nap_us(long us)
{
    struct timespec ts = {0, us * 1000};
    nanosleep(&ts, NULL);
}

static double mono_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- rank 0: the dispenser, shared by the coordinator and the local worker ---------- */

typedef struct coord {
    ve_sweepout *out;
    long first, chunk, total, nchunks;
    int window;
    pthread_mutex_t mu;
    long next_j;
    atomic_int fatal;
    ve_error err;                    /* first fatal error (under mu) */
    /* local worker */
    ve_sweeprun *ctx;
    atomic_int local_done;
} coord;

enum { DISP_STOP = -1, DISP_WAIT = -2 };

static long dispense(coord *c)
{
    pthread_mutex_lock(&c->mu);
    long j;
    if (ve_cli_stop || atomic_load(&c->fatal) || c->next_j >= c->nchunks)
        j = DISP_STOP;
    else if (c->next_j >= ve_sweepout_written_chunks(c->out) + c->window)
        j = DISP_WAIT;
    else
        j = c->next_j++;
    pthread_mutex_unlock(&c->mu);
    return j;
}

static void chunk_range(const coord *c, long j, long *first, long *n)
{
    *first = c->first + j * c->chunk;
    const long end = *first + c->chunk < c->total ? *first + c->chunk : c->total;
    *n = end - *first;
}

static void coord_fail(coord *c, const ve_error *e)
{
    pthread_mutex_lock(&c->mu);
    if (!atomic_load(&c->fatal)) {
        c->err = *e;
        atomic_store(&c->fatal, 1);
    }
    pthread_mutex_unlock(&c->mu);
}

static void *local_worker(void *arg)
{
    coord *c = arg;
    for (;;) {
        const long j = dispense(c);
        if (j == DISP_STOP)
            break;
        if (j == DISP_WAIT) {
            nap_us(200);
            continue;
        }
        long first, n;
        chunk_range(c, j, &first, &n);
        const char *rows;
        size_t len;
        long nf;
        ve_error e;
        ve_error_clear(&e);
        if (ve_sweeprun_compute(c->ctx, first, n, &rows, &len, &nf, &e) != VE_OK ||
            ve_sweepout_put(c->out, j, rows, len, nf, &e) != VE_OK) {
            coord_fail(c, &e);
            break;
        }
    }
    atomic_store(&c->local_done, 1);
    return NULL;
}

static void send_work(coord *c, int dest, long j)
{
    int64_t w[3] = {j, 0, 0};
    if (j >= 0) {
        long first, n;
        chunk_range(c, j, &first, &n);
        w[1] = first;
        w[2] = n;
    }
    MPI_OK(MPI_Send(w, 3, MPI_INT64_T, dest, TAG_WORK, MPI_COMM_WORLD));
}

static int run_root(const ve_sweep *sw, const char *file, const char *dir,
                    const ve_sweeprun_opts *o, int quiet, int size, int threads)
{
    long total = ve_sweep_nsamples(sw);
    if (o->limit > 0 && o->limit < total)
        total = o->limit;
    const long chunk = o->chunk > 0 ? o->chunk : ve_sweep_chunk(sw);
    coord c;
    memset(&c, 0, sizeof c);
    pthread_mutex_init(&c.mu, NULL);
    c.window = 4 * size + 4;
    c.chunk = chunk;
    c.total = total;
    ve_error err;
    ve_error_clear(&err);
    long next = 0;
    int rc = ve_sweepout_open(sw, dir, total, chunk, c.window, o->resume, &o->info, &c.out,
                              &next, &err);
    int status = rc == VE_OK ? 0 : ((rc == VE_ERR_ARG || rc == VE_ERR_PARSE ||
                                     rc == VE_ERR_RANGE) ? VE_EXIT_USAGE : VE_EXIT_FAIL);
    MPI_OK(MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD));
    if (status != 0) {
        fprintf(stderr, "vtolesc sweep: %s\n", err.msg);
        return status;
    }
    ve_cli_progress prog;
    ve_cli_progress_init(&prog, "vtolesc sweep", quiet);
    ve_sweepout_set_progress(c.out, ve_cli_progress_cb, &prog);
    c.first = next;
    c.nchunks = ve_sweepout_nchunks(c.out);
    const double t0 = mono_s();

    const char *rc_env = getenv("VTOLESC_MPI_ROOT_COMPUTE");
    const int root_computes = !(rc_env && strcmp(rc_env, "0") == 0) || size == 1;
    pthread_t th;
    int have_thread = 0;
    atomic_store(&c.local_done, 1);
    if (root_computes && c.nchunks > 0) {
        c.ctx = ve_sweeprun_create(sw, threads, chunk, &err);
        if (!c.ctx) {
            coord_fail(&c, &err);
        } else {
            atomic_store(&c.local_done, 0);
            if (pthread_create(&th, NULL, local_worker, &c) != 0) {
                atomic_store(&c.local_done, 1);
                ve_error_set(&err, VE_ERR_NOMEM, "cannot start the rank-0 worker thread");
                coord_fail(&c, &err);
            } else {
                have_thread = 1;
            }
        }
    }

    /* coordinator */
    const int nworkers = size - 1;
    int stopped = 0;
    long outstanding = 0;
    int *waiting = calloc((size_t)(nworkers > 0 ? nworkers : 1), sizeof *waiting);
    int nwait = 0;
    size_t rcap = (size_t)HDR_BYTES + 65536;
    char *rbuf = malloc(rcap);
    if (!waiting || !rbuf) {
        fprintf(stderr, "vtolesc sweep: out of memory\n");
        MPI_Abort(MPI_COMM_WORLD, VE_EXIT_FAIL);
    }
    long idle_us = 50;               /* poll back-off: 50 us .. 1 ms while idle */
    for (;;) {
        /* serve requests that waited for the window */
        while (nwait > 0) {
            const long j = dispense(&c);
            if (j == DISP_WAIT)
                break;
            const int dest = waiting[0];
            memmove(waiting, waiting + 1, (size_t)(nwait - 1) * sizeof *waiting);
            nwait--;
            send_work(&c, dest, j);
            if (j >= 0)
                outstanding++;
            else
                stopped++;
        }
        int flag = 0;
        MPI_Status st;
        MPI_OK(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st));
        if (!flag) {
            if (stopped == nworkers && outstanding == 0 && atomic_load(&c.local_done))
                break;
            nap_us(idle_us);
            if (idle_us < 1000)
                idle_us *= 2;
            continue;
        }
        idle_us = 50;
        if (st.MPI_TAG == TAG_REQ) {
            int64_t dummy;
            MPI_OK(MPI_Recv(&dummy, 1, MPI_INT64_T, st.MPI_SOURCE, TAG_REQ, MPI_COMM_WORLD,
                            MPI_STATUS_IGNORE));
            const long j = dispense(&c);
            if (j == DISP_WAIT) {
                waiting[nwait++] = st.MPI_SOURCE;
            } else {
                send_work(&c, st.MPI_SOURCE, j);
                if (j >= 0)
                    outstanding++;
                else
                    stopped++;
            }
        } else if (st.MPI_TAG == TAG_RESULT) {
            int count = 0;
            MPI_OK(MPI_Get_count(&st, MPI_BYTE, &count));
            if ((size_t)count > rcap) {
                char *nb = realloc(rbuf, (size_t)count);
                if (!nb) {
                    fprintf(stderr, "vtolesc sweep: out of memory\n");
                    MPI_Abort(MPI_COMM_WORLD, VE_EXIT_FAIL);
                }
                rbuf = nb;
                rcap = (size_t)count;
            }
            MPI_OK(MPI_Recv(rbuf, count, MPI_BYTE, st.MPI_SOURCE, TAG_RESULT, MPI_COMM_WORLD,
                            MPI_STATUS_IGNORE));
            outstanding--;
            int64_t h[3];
            memcpy(h, rbuf, sizeof h);
            if (count < HDR_BYTES || h[2] != (int64_t)(count - HDR_BYTES)) {
                ve_error_set(&err, VE_ERR_IO, "rank %d sent a malformed result", st.MPI_SOURCE);
                coord_fail(&c, &err);
            } else if (!atomic_load(&c.fatal)) {
                ve_error e;
                ve_error_clear(&e);
                if (ve_sweepout_put(c.out, (long)h[0], rbuf + HDR_BYTES, (size_t)h[2],
                                    (long)h[1], &e) != VE_OK)
                    coord_fail(&c, &e);
            }
        } else {
            fprintf(stderr, "vtolesc sweep: unexpected MPI message (tag %d from rank %d)\n",
                    st.MPI_TAG, st.MPI_SOURCE);
            MPI_Abort(MPI_COMM_WORLD, VE_EXIT_FAIL);
        }
    }
    if (have_thread)
        pthread_join(th, NULL);
    free(waiting);
    free(rbuf);
    ve_sweeprun_free(c.ctx);

    ve_sweeprun_report rep;
    memset(&rep, 0, sizeof rep);
    const long written = ve_sweepout_written_chunks(c.out);
    rep.total = total;
    rep.resumed_from = next;
    rep.done = next + written * chunk > total ? total : next + written * chunk;
    rep.elapsed_s = mono_s() - t0;
    int code;
    if (atomic_load(&c.fatal)) {
        rc = c.err.status ? c.err.status : VE_ERR_IO;
        err = c.err;
    } else if (written < c.nchunks) {
        rc = VE_SWEEPRUN_INTERRUPTED;
    } else {
        rc = VE_OK;
    }
    ve_error e2;
    ve_error_clear(&e2);
    rep.failed = ve_sweepout_failed(c.out);
    const int rc2 = ve_sweepout_close(c.out, rc == VE_OK, &e2);
    if (rc == VE_OK && rc2 != VE_OK) {
        rc = rc2;
        err = e2;
    }
    code = ve_cli_sweep_outcome("vtolesc sweep", file, dir, rc, &rep, &err, quiet);
    pthread_mutex_destroy(&c.mu);
    return code;
}

static int run_worker(const ve_sweep *sw, const ve_sweeprun_opts *o, int threads)
{
    int status = 0;
    MPI_OK(MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD));
    if (status != 0)
        return status;
    const long chunk = o->chunk > 0 ? o->chunk : ve_sweep_chunk(sw);
    ve_error err;
    ve_error_clear(&err);
    ve_sweeprun *ctx = ve_sweeprun_create(sw, threads, chunk, &err);
    if (!ctx) {
        fprintf(stderr, "vtolesc sweep (worker): %s\n", err.msg);
        MPI_Abort(MPI_COMM_WORLD, VE_EXIT_FAIL);
    }
    const size_t cap = (size_t)HDR_BYTES + (size_t)chunk * ve_sweeprun_row_max(ctx);
    if (cap > (size_t)INT_MAX) {
        fprintf(stderr, "vtolesc sweep (worker): chunk %ld too large for one MPI message\n",
                chunk);
        MPI_Abort(MPI_COMM_WORLD, VE_EXIT_FAIL);
    }
    char *sbuf = malloc(cap);
    if (!sbuf) {
        fprintf(stderr, "vtolesc sweep (worker): out of memory\n");
        MPI_Abort(MPI_COMM_WORLD, VE_EXIT_FAIL);
    }
    int64_t req = 0, w[3];
    MPI_OK(MPI_Send(&req, 1, MPI_INT64_T, 0, TAG_REQ, MPI_COMM_WORLD));
    MPI_OK(MPI_Recv(w, 3, MPI_INT64_T, 0, TAG_WORK, MPI_COMM_WORLD, MPI_STATUS_IGNORE));
    while (w[2] > 0) {
        MPI_OK(MPI_Send(&req, 1, MPI_INT64_T, 0, TAG_REQ, MPI_COMM_WORLD));   /* prefetch */
        const char *rows;
        size_t len;
        long nf;
        if (ve_sweeprun_compute(ctx, (long)w[1], (long)w[2], &rows, &len, &nf, &err) != VE_OK) {
            fprintf(stderr, "vtolesc sweep (worker): %s\n", err.msg);
            MPI_Abort(MPI_COMM_WORLD, VE_EXIT_FAIL);
        }
        const int64_t h[3] = {w[0], nf, (int64_t)len};
        memcpy(sbuf, h, sizeof h);
        memcpy(sbuf + HDR_BYTES, rows, len);
        MPI_OK(MPI_Send(sbuf, HDR_BYTES + (int)len, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD));
        MPI_OK(MPI_Recv(w, 3, MPI_INT64_T, 0, TAG_WORK, MPI_COMM_WORLD, MPI_STATUS_IGNORE));
    }
    free(sbuf);
    ve_sweeprun_free(ctx);
    return 0;
}

int ve_cli_sweep_mpi(const char *file, const char *dir, const ve_sweeprun_opts *o, int quiet)
{
    int provided = 0;
    MPI_OK(MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided));
    int rank = 0, size = 1;
    MPI_OK(MPI_Comm_rank(MPI_COMM_WORLD, &rank));
    MPI_OK(MPI_Comm_size(MPI_COMM_WORLD, &size));
    if (provided < MPI_THREAD_FUNNELED) {
        if (rank == 0)
            fprintf(stderr, "vtolesc sweep: the MPI library does not support "
                            "MPI_THREAD_FUNNELED\n");
        MPI_OK(MPI_Finalize());
        return VE_EXIT_FAIL;
    }
    ve_error err;
    ve_error_clear(&err);
    ve_sweep *sw = NULL;
    int ok = ve_sweep_load(file, &sw, &err) == VE_OK;
    unsigned long long hash = 0, root_hash = 0;
    if (ok && ve_sweep_resolved_hash(sw, &hash, &err) != VE_OK)
        ok = 0;
    int all_ok = 0;
    MPI_OK(MPI_Allreduce(&ok, &all_ok, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD));
    if (!all_ok) {
        if (!ok && (rank == 0 || rank == 1))
            fprintf(stderr, "vtolesc sweep%s: %s\n", rank ? " (rank 1)" : "", err.msg);
        ve_sweep_free(sw);
        MPI_OK(MPI_Finalize());
        return VE_EXIT_USAGE;
    }
    root_hash = hash;
    MPI_OK(MPI_Bcast(&root_hash, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD));
    int same = root_hash == hash, all_same = 0;
    MPI_OK(MPI_Allreduce(&same, &all_same, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD));
    if (!all_same) {
        if (!same)
            fprintf(stderr, "vtolesc sweep (rank %d): %s resolves differently here than on "
                            "rank 0 (different file contents or data?)\n", rank, file);
        ve_sweep_free(sw);
        MPI_OK(MPI_Finalize());
        return VE_EXIT_USAGE;
    }
    const int threads = o->threads > 0 ? o->threads : omp_get_max_threads();
    ve_cli_sweep_signals();          /* workers too: they stop when rank 0 says so */
    int code;
    if (rank == 0) {
        char defdir[PATH_MAX];
        if (!dir) {
            snprintf(defdir, sizeof defdir, "out/%s", ve_sweep_name(sw));
            dir = defdir;
        }
        code = run_root(sw, file, dir, o, quiet, size, threads);
    } else {
        code = run_worker(sw, o, threads);
    }
    MPI_OK(MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD));
    ve_sweep_free(sw);
    MPI_OK(MPI_Finalize());
    return code;
}
