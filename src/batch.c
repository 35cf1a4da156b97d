/* SPDX-License-Identifier: MIT */
/*
 * The batch entry: n independent solves, optionally over POSIX threads.
 *
 * Determinism: every element is computed from its own inputs alone, either by
 * the lane kernel (src/batch_simd.c, the same operations in the same order as
 * the single call) or by ffe_front_facing_want itself, so neither the ISA nor
 * the partition over threads can change a bit of any result.
 *
 * Threads rebalance: the elements are claimed in chunks of BATCH_CHUNK from
 * an atomic counter shared by the threads of one call (on the caller's stack:
 * no allocation, no global state), so a thread slowed down by other work on
 * its core takes fewer chunks. Below BATCH_MIN_PER_THREAD elements per thread
 * fewer threads are started (thread start-up costs more than it saves). If a
 * thread cannot be created the others take its share.
 *
 * Building with -DFFE_NO_THREADS removes the thread support (threads > 1 then
 * runs on the calling thread). With glibc >= 2.34 the POSIX threads are part of
 * libc itself; elsewhere link with -pthread.
 */
#if !defined(FFE_NO_THREADS) && !defined(__GNUC__)
#define FFE_NO_THREADS /* the chunk counter uses the __atomic builtins */
#endif
#ifndef FFE_NO_THREADS
#define _POSIX_C_SOURCE 200112L
#include <pthread.h>
#endif
#include <math.h>
#include "internal.h"

/* Largest number of threads a call starts (the rest is ignored). */
enum { BATCH_MAX_THREADS = 64 };

/* Elements claimed at a time (a multiple of every lane count): about 20-100 us
 * of work, so that claiming costs nothing and the tail is short. */
enum { BATCH_CHUNK = 512 };

/* Fewest elements per started thread. Creating and joining a thread was
 * measured at 9 us (median; bench/bench_batch.c), about 100 elements of the
 * kernel (about 0.1 us each on the generic scene): with 1024 per thread the
 * start-up stays under about 10% and each thread claims at least two chunks. */
enum { BATCH_MIN_PER_THREAD = 1024 };

typedef struct batch_shared {
    const ffei_batch_job *job;
    ffei_batch_isa isa;
    size_t n;
    size_t next; /* the first element not yet claimed; only through __atomic builtins */
} batch_shared;

static void run_chunks(batch_shared *sh)
{
#ifndef FFE_NO_THREADS
    for (;;) {
        size_t begin = __atomic_fetch_add(&sh->next, (size_t)BATCH_CHUNK, __ATOMIC_RELAXED);
        if (begin >= sh->n)
            return;
        size_t end = sh->n - begin < BATCH_CHUNK ? sh->n : begin + BATCH_CHUNK;
        ffei_batch_range(sh->isa, sh->job, begin, end, NULL, NULL);
    }
#else
    ffei_batch_range(sh->isa, sh->job, 0, sh->n, NULL, NULL);
#endif
}

#ifndef FFE_NO_THREADS
static void *thread_main(void *arg)
{
    run_chunks((batch_shared *)arg);
    return NULL;
}
#endif

static ffe_status batch_run(ffei_batch_isa isa, size_t min_per_thread, size_t n,
                            const double *centers, const double *axes_x, const double *axes_y,
                            const double *len_x, const double *len_y,
                            const ffe_batch_options *options, double tol, ffe_cone *out,
                            ffe_error_bound *bounds, ffe_status *item_status);

ffe_status ffei_batch_with_isa(ffei_batch_isa isa, size_t min_per_thread, size_t n,
                              const double *centers,
                              const double *axes_x, const double *axes_y, const double *len_x,
                              const double *len_y, const ffe_batch_options *options,
                              ffe_cone *out, ffe_status *item_status)
{
    return batch_run(isa, min_per_thread, n, centers, axes_x, axes_y, len_x, len_y, options, 0.0,
                     out, NULL, item_status);
}

/* tol = 0: the default evaluation (bounds unused); else each element by
 * ffe_front_facing_tol (src/batch_simd.c, range_tol). */
static ffe_status batch_run(ffei_batch_isa isa, size_t min_per_thread, size_t n,
                            const double *centers, const double *axes_x, const double *axes_y,
                            const double *len_x, const double *len_y,
                            const ffe_batch_options *options, double tol, ffe_cone *out,
                            ffe_error_bound *bounds, ffe_status *item_status)
{
    ffe_batch_options opt = {FFE_WANT_ALL, 0.0, 1};
    if (options)
        opt = *options;
    if ((opt.want & ~FFE_WANT_ALL) || !(opt.min_solid_angle >= 0.0) || opt.threads < 0
        || !ffei_batch_isa_available(isa)
        || (tol != 0.0 && !(tol >= FFE_TOL_MIN && tol <= FFE_TOL_MAX)))
        return FFE_ERR_BAD_OPTION;
    if (n == 0)
        return FFE_OK;
    if (!centers || !axes_x || !axes_y || !len_x || !len_y || !out || !item_status
        || (tol != 0.0 && !bounds))
        return FFE_ERR_NULL_POINTER;
    ffei_batch_job job = {centers, axes_x, axes_y, len_x, len_y, opt.want, opt.min_solid_angle,
                         out, item_status, tol, bounds};
    batch_shared sh = {&job, isa, n, 0};
    size_t threads = opt.threads > 1 ? (size_t)opt.threads : 1;
    if (threads > BATCH_MAX_THREADS)
        threads = BATCH_MAX_THREADS;
    size_t useful = n / (min_per_thread > 0 ? min_per_thread : 1); /* threads worth starting */
    if (threads > useful)
        threads = useful > 1 ? useful : 1;
#ifndef FFE_NO_THREADS
    pthread_t ids[BATCH_MAX_THREADS];
    int started[BATCH_MAX_THREADS] = {0};
    for (size_t t = 1; t < threads; ++t)
        started[t] = pthread_create(&ids[t], NULL, thread_main, &sh) == 0;
    run_chunks(&sh);
    for (size_t t = 1; t < threads; ++t)
        if (started[t])
            pthread_join(ids[t], NULL);
#else
    (void)threads;
    run_chunks(&sh);
#endif
    return FFE_OK;
}

ffe_status ffe_front_facing_batch(size_t n, const double *centers, const double *axes_x,
                                  const double *axes_y, const double *len_x,
                                  const double *len_y, const ffe_batch_options *options,
                                  ffe_cone *out, ffe_status *item_status)
{
    return ffei_batch_with_isa(ffei_batch_best_isa(), BATCH_MIN_PER_THREAD, n, centers, axes_x,
                              axes_y, len_x, len_y, options, out, item_status);
}

ffe_status ffe_front_facing_batch_tol(size_t n, const double *centers, const double *axes_x,
                                      const double *axes_y, const double *len_x,
                                      const double *len_y, const ffe_batch_options *options,
                                      double tol, ffe_cone *out, ffe_error_bound *bounds,
                                      ffe_status *item_status)
{
    if (!(tol >= FFE_TOL_MIN && tol <= FFE_TOL_MAX)) /* 0 (the default mode inside) included */
        return FFE_ERR_BAD_OPTION;
    return batch_run(ffei_batch_best_isa(), BATCH_MIN_PER_THREAD, n, centers, axes_x, axes_y,
                     len_x, len_y, options, tol, out, bounds, item_status);
}
