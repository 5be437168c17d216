/*
 * bench_main_example.c - example harness for the instruction-count bench.
 *
 * Calls work() N_ITERS times between bench_start()/bench_stop() with an
 * input that changes every iteration; every output goes to a volatile sink
 * so nothing can be optimised away or hoisted out of the window.
 * Pure single precision: build with -Wdouble-promotion and check that
 * `arm-none-eabi-nm -u bench_main_example.o` lists no __aeabi_d* helpers.
 *
 * Output (semihosting console):
 *   example: n=<N_ITERS> acc=<hex bits> last=<hex bits> check=<ok|BAD>
 */
#include <math.h>
#include <stdint.h>

#include "bench.h"
#include "semihost.h"

#ifndef N_ITERS
#define N_ITERS 100
#endif

static const float gains[3] = { 0.75f, -0.125f, 2.0f };

static volatile float sink;
/* Initialised and volatile: lives in .data and is read from memory every
 * iteration; main() also checks its value, which verifies the start-up
 * copy of .data (a wrong copy shows up as check=BAD). */
static volatile float x_step = 0.0371f;

__attribute__((noinline)) float work(float x)
{
    float s = sqrtf(x * x + 1.0f);
    float e = expf(-0.5f * x);
    return gains[0] * s * e + gains[1] * x + gains[2] * (s - e) * x;
}

int main(void)
{
    float x = 0.01f;
    float acc = 0.0f;
    float y = 0.0f;
    const uint32_t n = (uint32_t)N_ITERS;
    uint32_t i;
    int ok;

    bench_start();
    for (i = 0; i < n; i++) {
        y = work(x);
        sink = y;
        acc += y;
        x += x_step;
    }
    bench_stop();

    /* Sanity: .data was copied and the result is finite and non-zero. */
    ok = x_step == 0.0371f && isfinite(acc) && acc != 0.0f;

    semihost_write0("example: n=");
    semihost_put_u32(n);
    semihost_write0(" acc=");
    semihost_put_f32(acc);
    semihost_write0(" last=");
    semihost_put_f32(y);
    semihost_write0(ok ? " check=ok\n" : " check=BAD\n");
    return ok ? 0 : 1;
}
