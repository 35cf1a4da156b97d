/* SPDX-License-Identifier: MIT */
/* Baselines of the benchmark (bench/baselines.c); not part of the library. */
#ifndef FFE_BENCH_BASELINES_H
#define FFE_BENCH_BASELINES_H
#include "ffe.h"

/* the published method (explicit Q) with cyclic Jacobi / LAPACK dsyevr */
ffe_status bench_seed_jacobi(const double c[3], const double vx[3], const double vy[3],
                             double lx, double ly, ffe_cone *out);
ffe_status bench_seed_dsyevr(const double c[3], const double vx[3], const double vy[3],
                             double lx, double ly, ffe_cone *out);
/* the LTC disk-light shaders' approach: Blinn's cubic, closed-form axis, with
 * the library's input checks and breakdown detection ("guarded") */
ffe_status bench_ltc_blinn(const double c[3], const double vx[3], const double vy[3],
                           double lx, double ly, ffe_cone *out);
/* Tight transcriptions (no checks, straight-line code; always FFE_OK, NaN
 * where the method breaks down): tangents + dir, or the full result with the
 * library's solid-angle kernel (ffe_cone_solid_angle). */
ffe_status bench_tight_published_tangents_dir(const double c[3], const double vx[3],
                                              const double vy[3], double lx, double ly,
                                              ffe_cone *out);
ffe_status bench_tight_published_full(const double c[3], const double vx[3], const double vy[3],
                                      double lx, double ly, ffe_cone *out);
ffe_status bench_tight_ltc_tangents_dir(const double c[3], const double vx[3], const double vy[3],
                                        double lx, double ly, ffe_cone *out);
ffe_status bench_tight_ltc_full(const double c[3], const double vx[3], const double vy[3],
                                double lx, double ly, ffe_cone *out);
#endif
