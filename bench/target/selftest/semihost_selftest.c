/*
 * semihost_selftest.c - exercises the runtime: semihosting file I/O,
 * exit-status propagation, fault reporting and multi-window counting.
 * Driven by selftest/run_selftest.py; not part of any product.
 *
 * Input file "selftest_in.bin" (QEMU's working directory), little endian:
 *   uint32 magic = 0x48434e42 ("BNCH"), uint32 count, uint32 exit_code,
 *   uint32 action (0 = normal, 1 = execute UDF -> UsageFault/HardFault),
 *   float  x[count]
 * For each x: one measurement window around y = 2 * sqrtf(x).
 * Output file "selftest_out.bin": float y[count].
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "bench.h"
#include "semihost.h"

#define MAX_SAMPLES 1024
#define MAGIC 0x48434e42u

static uint32_t inbuf[4 + MAX_SAMPLES];
static float out[MAX_SAMPLES];
static volatile float sink;

static int fail(const char *msg)
{
    semihost_write0("selftest: FAIL ");
    semihost_write0(msg);
    semihost_write0("\n");
    return 99;
}

int main(void)
{
    long n;
    uint32_t count, i;
    const float *x;
    char small[4];

    /* error paths of semihost_read_file */
    if (semihost_read_file("does/not/exist.bin", small, sizeof small) != -1) {
        return fail("missing file not reported");
    }
    if (semihost_read_file("selftest_in.bin", small, sizeof small) != -2) {
        return fail("too-large file not reported");
    }

    n = semihost_read_file("selftest_in.bin", inbuf, sizeof inbuf);
    if (n < 16 || inbuf[0] != MAGIC) {
        return fail("bad input file");
    }
    count = inbuf[1];
    if ((unsigned long)n != 16u + 4u * count) {
        return fail("size mismatch");
    }
    if (inbuf[3] == 1u) {
        semihost_write0("selftest: executing UDF\n");
        __asm__ volatile("udf #0");
    }
    x = (const float *)&inbuf[4];
    for (i = 0; i < count; i++) {
        float xi = x[i];
        float y;
        bench_start();
        y = 2.0f * sqrtf(xi);
        sink = y;
        bench_stop();
        out[i] = y;
    }
    if (semihost_write_file("selftest_out.bin", out, 4u * count) != (long)(4u * count)) {
        return fail("write_file");
    }
    semihost_write0("selftest: count=");
    semihost_put_u32(count);
    semihost_write0(" first=");
    semihost_put_f32(count ? out[0] : 0.0f);
    semihost_write0(" i32=");
    semihost_put_i32(-2147483647 - 1);
    semihost_write0(" u64=");
    semihost_put_u64(18446744073709551615ull);
    semihost_write0(" i64=");
    semihost_put_i64(-9223372036854775807ll - 1);
    semihost_write0(" hex64=");
    semihost_put_hex64(0x0123456789abcdefull);
    semihost_write0("\n");
    return (int)inbuf[2];
}
