/* bench_pipeline — mean time of one operating point (trim + linear model +
 * eigenvalues/eigenvectors + mode naming) over a sweep of load factors,
 * beside the bare LAPACKE_dgeev time (right eigenvectors) for the same
 * 8x8 matrices, measured in the same run.
 *
 * usage: bench_pipeline [points] [aircraft.yaml]   (defaults 2000, data/a7d.yaml) */
#include "loadhq/loadhq.h"

#include <lapacke.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    int npts = argc > 1 ? atoi(argv[1]) : 2000;
    const char *file = argc > 2 ? argv[2] : "data/a7d.yaml";
    if (npts < 1) {
        fprintf(stderr, "bench_pipeline: points must be positive\n");
        return 2;
    }
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *pt = malloc(sizeof *pt);
    double *mats = malloc(sizeof(double) * 64 * (size_t)npts);
    if (!ac || !pt || !mats)
        return 1;
    lhq_error e;
    if (lhq_aircraft_load(file, ac, &e) != LHQ_OK) {
        fprintf(stderr, "bench_pipeline: %s\n", e.msg);
        return 1;
    }
    const int reps = 5;
    double best_pipe = 1e30, best_eig = 1e30, best_full = 1e30, sink = 0.0;
    int full = ac->fcs.present ? lhq_point_config(ac, "full") : -2;
    for (int rep = 0; rep < reps; rep++) {
        double t0 = now();
        for (int i = 0; i < npts; i++) {
            lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 1.0 + 2.0 * i / (npts > 1 ? npts - 1 : 1)};
            if (lhq_point_run(ac, &s, LHQ_COMPAT_NONE, LHQ_FCS_BASIC, pt, &e) != LHQ_OK) {
                fprintf(stderr, "bench_pipeline: %s\n", e.msg);
                return 1;
            }
            memcpy(mats + 64 * i, pt->model.A, sizeof(double) * 64);
            sink += pt->modal.modes[0].re;
        }
        double t1 = now();
        for (int i = 0; i < npts; i++) {
            double a[64], wr[8], wi[8], vr[64];
            memcpy(a, mats + 64 * i, sizeof a);
            lapack_int info = LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', 8, a, 8, wr, wi, NULL, 8,
                                            vr, 8);
            if (info != 0)
                return 1;
            sink += wr[0];
        }
        double t2 = now();
        for (int i = 0; full >= 0 && i < npts; i++) {
            lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 1.0 + 2.0 * i / (npts > 1 ? npts - 1 : 1)};
            if (lhq_point_run(ac, &s, LHQ_COMPAT_NONE, full, pt, &e) != LHQ_OK) {
                fprintf(stderr, "bench_pipeline: %s\n", e.msg);
                return 1;
            }
            sink += pt->modal.modes[0].re;
        }
        double t3 = now();
        if (t3 - t2 < best_full)
            best_full = t3 - t2;
        if (t1 - t0 < best_pipe)
            best_pipe = t1 - t0;
        if (t2 - t1 < best_eig)
            best_eig = t2 - t1;
    }
    double per_pipe = best_pipe / npts * 1e6, per_eig = best_eig / npts * 1e6;
    printf("loadhq bench_pipeline: %s, %d load factors from 1 to 3 g, best of %d runs\n",
           ac->name, npts, reps);
    printf("  operating point (trim + A,B + dgeev left/right vectors + naming): %9.2f us\n",
           per_pipe);
    printf("  bare LAPACKE_dgeev, 8x8, right eigenvectors:                      %9.2f us\n",
           per_eig);
    printf("  ratio pipeline / bare dgeev:                                      %9.2f\n",
           per_pipe / per_eig);
    printf("  operating points per second:                                      %9.0f\n",
           1e6 / per_pipe);
    if (full >= 0)
        printf("  with the 'full' flight control system (17 states, assembly):     %9.2f us\n",
               best_full / npts * 1e6);
    if (sink == 12345.678)
        puts("");
    free(ac);
    free(pt);
    free(mats);
    return 0;
}
