/*
 * m4_step.c - bare-metal Cortex-M4F harness for one generated controller,
 * run under qemu-system-arm -M mps2-an386 with bench/target's insn_count
 * plugin.  One measurement window per step: bench_start(); <ctrl>_step();
 * bench_stop();  so the plugin's per-window counts are the instructions of
 * each step (plus the fixed 2-instruction window overhead and the few
 * instructions that set up the call's arguments).
 *
 * Built by codegen/bench.py (bench/harness.py) with bench/target/Makefile:
 *   APP_SRCS="<gen>/marc.c bench/m4_step.c"
 *   APP_CFLAGS="-I<gen> -I<dir of bench_inputs.h> -DCTRL=marc -fstack-usage"
 * bench_inputs.h (written by the benchmark) defines BENCH_ROWS and
 * bench_input_data[BENCH_ROWS * n_inputs] (marc_real_t, i.e. float), a
 * closed-loop record of the controller's inputs.  The stress record also
 * defines BENCH_THETA_HAT and bench_theta[BENCH_ROWS], the theta_hat set before
 * each step (the projection's tails).
 */
#include <stddef.h>
#include "bench.h"
#include "semihost.h"

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define STR_(a) #a
#define STR(a) STR_(a)
#define HDR(a) STR(a.h)
#include HDR(CTRL)
#include "bench_inputs.h"

typedef CAT(CTRL, _params_t) params_t;
typedef CAT(CTRL, _state_t) state_t;
typedef CAT(CTRL, _inputs_t) inputs_t;
typedef CAT(CTRL, _outputs_t) outputs_t;

static params_t p;
static state_t x;
static outputs_t y[BENCH_ROWS];

int main(void)
{
    const inputs_t *u = (const inputs_t *)(const void *)bench_input_data;
    const marc_real_t *r;
    marc_real_t sum = 0.0f;
    size_t k, i;

    CAT(CTRL, _init)(&p, &x);
    for (k = 0; k < BENCH_ROWS; ++k) {
#ifdef BENCH_THETA_HAT
        x.theta_hat = bench_theta[k];   /* stress record: the projection's tails */
#endif
        bench_start();
        CAT(CTRL, _step)(&p, &x, &u[k], &y[k]);
        bench_stop();
    }
    r = (const marc_real_t *)(const void *)y;
    for (i = 0; i < BENCH_ROWS * (sizeof(outputs_t) / sizeof(marc_real_t)); ++i) {
        sum += r[i];
    }
    semihost_write0(STR(CTRL) " steps=");
    semihost_put_u32((unsigned)BENCH_ROWS);
    semihost_write0(" checksum=");
    semihost_put_f32(sum);
    semihost_write0("\n");
    return 0;
}
