/*
 * host_step.c - host timing / counting harness for one generated controller.
 *
 * Built once per controller by codegen/bench/host.py (flags from codegen/toolchain.py):
 *   gcc -std=c99 -O2 -ffp-contract=off -fno-fast-math -DCTRL=marc \
 *       -I<generated dir> host_step.c marc.c -lm
 *
 * Usage: host_step MODE INPUTS.bin ROWS PASSES
 *   INPUTS.bin: ROWS rows of <ctrl>_inputs_t (marc_real_t fields, native
 *               byte order), a realistic closed-loop record.
 *   MODE time : warm-up pass, then PASSES passes over the record.  Every
 *               step is timed on its own with clock_gettime(CLOCK_MONOTONIC)
 *               and the timer's own cost (median of empty intervals) is
 *               subtracted; then every pass is timed as a whole, and the
 *               median pass gives the throughput (batch_ns).  Prints JSON.
 *   MODE count: PASSES passes over the record, no timing (for callgrind with
 *               --toggle-collect=<ctrl>_step).  Prints one JSON object.
 * The state is reset before every pass (outside the timed region), so every
 * pass walks the same state trajectory.  Outputs are stored per row and
 * checksummed afterwards, so nothing can be folded away.
 */
#define _POSIX_C_SOURCE 199309L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifndef CTRL
#error "define CTRL (controller name, e.g. -DCTRL=marc)"
#endif
#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define STR_(a) #a
#define STR(a) STR_(a)
#define HDR(a) STR(a.h)
#include HDR(CTRL)

typedef CAT(CTRL, _params_t) params_t;
typedef CAT(CTRL, _state_t) state_t;
typedef CAT(CTRL, _inputs_t) inputs_t;
typedef CAT(CTRL, _outputs_t) outputs_t;
#define CTRL_INIT CAT(CTRL, _init)
#define CTRL_RESET CAT(CTRL, _reset)
#ifndef CTRL_STEP   /* -DCTRL_STEP=marc_hand_step: the hand-written floor (bench/hand) */
#define CTRL_STEP CAT(CTRL, _step)
#else
void CTRL_STEP(const params_t *p, state_t *x, const inputs_t *u_in, outputs_t *y);
#endif

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double quantile(double *v, size_t n, double q)  /* v sorted */
{
    size_t i = (size_t)(q * (double)(n - 1) + 0.5);
    return v[i < n ? i : n - 1];
}

/* OUTPUT_SUM(s, y): s += each field of the outputs struct y in order, as a double
 * (the integer ones, fault words and flags, too); host_fields.h is written by
 * codegen/bench/host.py from the controller's outputs. */
#include "host_fields.h"

static double checksum(const outputs_t *y, size_t rows)
{
    size_t i;
    double s = 0.0;
    for (i = 0; i < rows; ++i) {
        OUTPUT_SUM(s, y[i]);
    }
    return s;
}

int main(int argc, char **argv)
{
    params_t p;
    state_t x;
    inputs_t *u;
    outputs_t *y;
    size_t rows, passes, k, j, n_samples, n_empty = 20000;
    double *dt, *empty, *pass_ns, overhead, t0, t1, sum0;
    FILE *f;
    int timing;

    if (argc != 5) {
        fprintf(stderr, "usage: %s time|count INPUTS.bin ROWS PASSES\n", argv[0]);
        return 2;
    }
    timing = strcmp(argv[1], "time") == 0;
    rows = (size_t)strtoul(argv[3], NULL, 10);
    passes = (size_t)strtoul(argv[4], NULL, 10);
    u = malloc(rows * sizeof *u);
    y = malloc(rows * sizeof *y);
    if (!u || !y || rows == 0 || passes == 0) {
        fprintf(stderr, "bad arguments\n");
        return 2;
    }
    f = fopen(argv[2], "rb");
    if (!f || fread(u, sizeof *u, rows, f) != rows) {
        fprintf(stderr, "cannot read %zu rows from %s\n", rows, argv[2]);
        return 2;
    }
    fclose(f);
    CTRL_INIT(&p, &x);

    /* Reference pass: its checksum is compared with the cffi binding's run. */
    CTRL_RESET(&p, &x);
    for (k = 0; k < rows; ++k) {
        CTRL_STEP(&p, &x, &u[k], &y[k]);
    }
    sum0 = checksum(y, rows);

    if (!timing) {
        for (j = 1; j < passes; ++j) {
            CTRL_RESET(&p, &x);
            for (k = 0; k < rows; ++k) {
                CTRL_STEP(&p, &x, &u[k], &y[k]);
            }
        }
        printf("{\"controller\": \"%s\", \"mode\": \"count\", \"steps\": %zu, "
               "\"checksum\": %.17g}\n", STR(CTRL), rows * passes, sum0);
        return checksum(y, rows) == sum0 ? 0 : 1;
    }

    /* Timer overhead: median of back-to-back clock_gettime intervals. */
    empty = malloc(n_empty * sizeof *empty);
    n_samples = rows * passes;
    dt = malloc(n_samples * sizeof *dt);
    pass_ns = malloc(passes * sizeof *pass_ns);
    if (!empty || !dt || !pass_ns) {
        return 2;
    }
    for (k = 0; k < n_empty; ++k) {
        t0 = now_ns();
        t1 = now_ns();
        empty[k] = t1 - t0;
    }
    qsort(empty, n_empty, sizeof *empty, cmp_double);
    overhead = quantile(empty, n_empty, 0.5);

    /* Warm-up: two untimed passes (caches, branch predictors, page faults). */
    for (j = 0; j < 2; ++j) {
        CTRL_RESET(&p, &x);
        for (k = 0; k < rows; ++k) {
            CTRL_STEP(&p, &x, &u[k], &y[k]);
        }
    }
    /* Per-step latency. */
    for (j = 0; j < passes; ++j) {
        CTRL_RESET(&p, &x);
        for (k = 0; k < rows; ++k) {
            t0 = now_ns();
            CTRL_STEP(&p, &x, &u[k], &y[k]);
            t1 = now_ns();
            dt[j * rows + k] = t1 - t0 - overhead;
        }
    }
    if (checksum(y, rows) != sum0) {
        fprintf(stderr, "checksum changed between passes\n");
        return 1;
    }
    /* Throughput: each pass timed as a whole (reset included, it is tiny);
       the median pass, so that a preempted pass does not count. */
    for (j = 0; j < passes; ++j) {
        t0 = now_ns();
        CTRL_RESET(&p, &x);
        for (k = 0; k < rows; ++k) {
            CTRL_STEP(&p, &x, &u[k], &y[k]);
        }
        t1 = now_ns();
        pass_ns[j] = (t1 - t0) / (double)rows;
    }
    qsort(pass_ns, passes, sizeof *pass_ns, cmp_double);
    if (checksum(y, rows) != sum0) {
        fprintf(stderr, "checksum changed between passes\n");
        return 1;
    }
    qsort(dt, n_samples, sizeof *dt, cmp_double);
    printf("{\"controller\": \"%s\", \"mode\": \"time\", \"steps\": %zu, "
           "\"median_ns\": %.3f, \"p99_ns\": %.3f, \"max_ns\": %.3f, \"min_ns\": %.3f, "
           "\"batch_ns\": %.3f, \"timer_overhead_ns\": %.3f, \"checksum\": %.17g}\n",
           STR(CTRL), n_samples, quantile(dt, n_samples, 0.5), quantile(dt, n_samples, 0.99),
           dt[n_samples - 1], dt[0], quantile(pass_ns, passes, 0.5), overhead, sum0);
    free(dt);
    free(pass_ns);
    free(empty);
    free(u);
    free(y);
    return 0;
}
