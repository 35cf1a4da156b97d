/*
 * The batch entry: n independent solves, optionally split over POSIX threads.
 *
 * Determinism: every element is computed by ffe_front_facing_want alone, from
 * its own inputs, so the partition over threads cannot change a bit of any
 * result. The elements are split into contiguous chunks, one per thread; the
 * calling thread takes the first. If a thread cannot be created its chunk is
 * done by the calling thread. No heap allocation.
 *
 * Building with -DFFE_NO_THREADS removes the thread support (threads > 1 then
 * runs on the calling thread). With glibc >= 2.34 the POSIX threads are part of
 * libc itself; elsewhere link with -pthread.
 */
#ifndef FFE_NO_THREADS
#define _POSIX_C_SOURCE 200112L
#include <pthread.h>
#endif
#include <math.h>
#include "internal.h"

/* Largest number of threads a call starts (the rest is ignored). */
enum { BATCH_MAX_THREADS = 64 };

typedef struct batch_job {
    size_t begin, end;
    const double *centers, *axes_x, *axes_y, *len_x, *len_y;
    unsigned want;
    double min_solid_angle;
    ffe_cone *out;
    ffe_status *item_status;
} batch_job;

static void run_job(const batch_job *job)
{
    for (size_t i = job->begin; i < job->end; ++i) {
        const double *c = job->centers + 3 * i, *vx = job->axes_x + 3 * i, *vy = job->axes_y + 3 * i;
        double lx = job->len_x[i], ly = job->len_y[i];
        if (job->min_solid_angle > 0.0) {
            double lower, upper;
            ffe_status st = ffe_solid_angle_bounds(c, vx, vy, lx, ly, &lower, &upper);
            if (st != FFE_OK) {
                job->item_status[i] = st;
                continue;
            }
            if (upper < job->min_solid_angle) {
                job->item_status[i] = FFE_CULLED;
                continue;
            }
        }
        job->item_status[i] = ffe_front_facing_want(c, vx, vy, lx, ly, job->want, &job->out[i]);
    }
}

#ifndef FFE_NO_THREADS
static void *thread_main(void *arg)
{
    run_job((const batch_job *)arg);
    return NULL;
}
#endif

ffe_status ffe_front_facing_batch(size_t n, const double *centers, const double *axes_x,
                                  const double *axes_y, const double *len_x,
                                  const double *len_y, const ffe_batch_options *options,
                                  ffe_cone *out, ffe_status *item_status)
{
    ffe_batch_options opt = {FFE_WANT_ALL, 0.0, 1};
    if (options)
        opt = *options;
    if ((opt.want & ~FFE_WANT_ALL) || !(opt.min_solid_angle >= 0.0) || opt.threads < 0)
        return FFE_ERR_BAD_OPTION;
    if (n == 0)
        return FFE_OK;
    if (!centers || !axes_x || !axes_y || !len_x || !len_y || !out || !item_status)
        return FFE_ERR_NULL_POINTER;
    size_t threads = opt.threads > 1 ? (size_t)opt.threads : 1;
    if (threads > BATCH_MAX_THREADS)
        threads = BATCH_MAX_THREADS;
    if (threads > n)
        threads = n;
    batch_job jobs[BATCH_MAX_THREADS];
    size_t chunk = n / threads, extra = n % threads, begin = 0;
    for (size_t t = 0; t < threads; ++t) {
        size_t len = chunk + (t < extra ? 1 : 0);
        batch_job job = {begin, begin + len, centers, axes_x, axes_y, len_x, len_y,
                         opt.want, opt.min_solid_angle, out, item_status};
        jobs[t] = job;
        begin += len;
    }
#ifndef FFE_NO_THREADS
    pthread_t ids[BATCH_MAX_THREADS];
    int started[BATCH_MAX_THREADS] = {0};
    for (size_t t = 1; t < threads; ++t)
        started[t] = pthread_create(&ids[t], NULL, thread_main, &jobs[t]) == 0;
    run_job(&jobs[0]);
    for (size_t t = 1; t < threads; ++t) {
        if (started[t])
            pthread_join(ids[t], NULL);
        else
            run_job(&jobs[t]);
    }
#else
    for (size_t t = 0; t < threads; ++t)
        run_job(&jobs[t]);
#endif
    return FFE_OK;
}
