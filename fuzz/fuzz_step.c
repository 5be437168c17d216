/* libFuzzer harness for the generated force-loop controllers (arc, marc), built
 * with -fsanitize=fuzzer,address,undefined against a double or a float render of
 * generated C (marc_real_t decides).  The fuzzer's bytes become a sequence of
 * measurements (good, extreme, NaN/inf/absurd, raw bit patterns); each step is
 * checked and any violation abort()s:
 *   - x_sp finite and |x_sp| <= x_sp_max, i_sv finite;
 *   - fault == sum of 2^i over inputs i with !(|u_i| <= limit_i); on a fault
 *     x_sp == i_sv == 0 and the state is unchanged (bit for bit);
 *   - every state finite; theta_hat in [theta_1m - min(pi_delta, theta_1m/2),
 *     theta_1M + pi_delta]; (marc) the estimator's variances in (0, P(t0)], P(t0) the
 *     prior of a parameter uniform over its bounds (range^2 / 12);
 *   - recovery: a second instance fed only the good samples gives the same
 *     outputs, bit for bit, as the first on those samples.
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "arc.h"
#include "marc.h"

#define MAX_STEPS 256U

#define CHECK(cond, what) do { if (!(cond)) { \
    fprintf(stderr, "fuzz_step: invariant violated at step %u: %s\n", (unsigned)k, what); \
    abort(); } } while (0)

static marc_real_t rabs(marc_real_t v) { return v < (marc_real_t)0 ? -v : v; }
static int finite_r(marc_real_t v) { return isfinite(v) ? 1 : 0; }

/* One measurement from the byte stream; *pos advances.  limit: the guard's limit. */
static marc_real_t take(const uint8_t *d, size_t n, size_t *pos, marc_real_t typical, marc_real_t limit)
{
    uint8_t sel;
    int16_t i16 = 0;
    if (*pos >= n) {
        return (marc_real_t)0;
    }
    sel = d[(*pos)++];
    if ((sel & 3U) == 0U) {                /* raw bit pattern */
        marc_real_t v = (marc_real_t)0;
        if (*pos + sizeof v <= n) {
            memcpy(&v, d + *pos, sizeof v);
            *pos += sizeof v;
        }
        return v;
    }
    if (*pos + 2U <= n) {
        memcpy(&i16, d + *pos, 2U);
        *pos += 2U;
    }
    switch (sel & 3U) {
    case 1U:                               /* good: within the typical range */
        return typical * (marc_real_t)i16 / (marc_real_t)32768;
    case 2U: {                             /* special values */
        const marc_real_t special[8] = { (marc_real_t)NAN, (marc_real_t)INFINITY, -(marc_real_t)INFINITY,
            limit, -limit, limit * (marc_real_t)1.0001, (marc_real_t)0, (marc_real_t)1e30 };
        return special[(uint16_t)i16 % 8U];
    }
    default:                               /* plausible but extreme: up to the limit */
        return limit * (marc_real_t)i16 / (marc_real_t)32767;
    }
}

/* The real fields of the state: everything from x_f on (started, a uint32_t flag,
 * comes first and is checked on its own). */
#define STATE_N(T) ((sizeof(T) - offsetof(T, x_f)) / sizeof(marc_real_t))

#define FUZZ_LAW(LAW, IS_MARC)                                                                   \
static void fuzz_##LAW(const uint8_t *d, size_t n)                                                \
{                                                                                                  \
    LAW##_params_t p;                                                                              \
    LAW##_state_t x, x0, xc;                                                                       \
    static LAW##_inputs_t u[MAX_STEPS];                                                            \
    static LAW##_outputs_t y[MAX_STEPS], yc;                                                       \
    marc_real_t s[STATE_N(LAW##_state_t)];                                                        \
    size_t pos = 0U, j;                                                                           \
    unsigned k;                                                                                    \
    marc_real_t lo, hi, Fm, vm;                                                                    \
    LAW##_init(&p, &x);                                                                            \
    LAW##_init(&p, &xc);                                                                           \
    Fm = p.F_max; vm = p.v_max;                                                                    \
    lo = p.theta_1m - fmin_r(p.pi_delta, p.theta_1m / (marc_real_t)2);                            \
    hi = p.theta_1M + p.pi_delta;                                                                  \
    for (k = 0U; k < MAX_STEPS && pos < n; ++k) {                                                  \
        unsigned bits = 0U;                                                                        \
        u[k].F_d = take(d, n, &pos, (marc_real_t)3000, Fm);                                        \
        u[k].F = take(d, n, &pos, (marc_real_t)3000, Fm);                                          \
        u[k].v_rel = take(d, n, &pos, (marc_real_t)0.5, vm);                                       \
        if (!(rabs(u[k].F_d) <= Fm)) { bits |= 1U; }                                               \
        if (!(rabs(u[k].F) <= Fm)) { bits |= 2U; }                                                 \
        if (!(rabs(u[k].v_rel) <= vm)) { bits |= 4U; }                                             \
        x0 = x;                                                                                    \
        LAW##_step(&p, &x, &u[k], &y[k]);                                                          \
        CHECK(finite_r(y[k].x_sp) && rabs(y[k].x_sp) <= p.x_sp_max, "x_sp finite, within x_sp_max"); \
        CHECK(finite_r(y[k].i_sv), "i_sv finite");                                                 \
        CHECK(y[k].fault == bits, "fault bits == invalid inputs");                                 \
        CHECK(x.started <= 1U, "started is 0 or 1");                                               \
        memcpy(s, &x.x_f, sizeof s);                                                               \
        for (j = 0U; j < STATE_N(LAW##_state_t); ++j) { CHECK(finite_r(s[j]), "state finite"); }    \
        CHECK(x.theta_hat >= lo && x.theta_hat <= hi, "theta_hat within the projection range");   \
        if (IS_MARC) { MARC_CHECKS }                                                               \
        if (bits != 0U) {                                                                          \
            CHECK(y[k].x_sp == (marc_real_t)0 && y[k].i_sv == (marc_real_t)0, "spool 0 on a fault"); \
            CHECK(memcmp(&x, &x0, sizeof x) == 0, "state held on a fault");                         \
        } else {                                                                                   \
            LAW##_step(&p, &xc, &u[k], &yc);                                                       \
            CHECK(memcmp(&yc, &y[k], sizeof yc) == 0, "recovery: same outputs as the clean run");  \
        }                                                                                          \
    }                                                                                              \
}

static marc_real_t fmin_r(marc_real_t a, marc_real_t b) { return a < b ? a : b; }

#define MARC_CHECKS
FUZZ_LAW(arc, 0)
#undef MARC_CHECKS
/* P(t0) of models/marc.prior_variances, as the generated reset computes it */
#define P0_TH(p) (((p).theta_1M - (p).theta_1m) * ((p).theta_1M - (p).theta_1m) / (marc_real_t)12)
#define P0_LAM(p) ((((marc_real_t)2 * (p).kappa_d) * ((marc_real_t)2 * (p).kappa_d)) / (marc_real_t)12)
#define P0_KF(p) (((p).k_f_M - (p).k_f_m) * ((p).k_f_M - (p).k_f_m) / (marc_real_t)12)
#define MARC_CHECKS                                                                           \
    CHECK(x.P11 > (marc_real_t)0 && x.P11 <= P0_TH(p) * (marc_real_t)1.000001, "0 < P11 <= P(t0)"); \
    CHECK(x.P22 > (marc_real_t)0 && x.P22 <= P0_LAM(p) * (marc_real_t)1.000001, "0 < P22 <= P(t0)"); \
    CHECK(x.P33 > (marc_real_t)0 && x.P33 <= P0_KF(p) * (marc_real_t)1.000001, "0 < P33 <= P(t0)");
FUZZ_LAW(marc, 1)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1U) {
        return 0;
    }
    if ((data[0] & 1U) != 0U) {
        fuzz_marc(data + 1, size - 1U);
    } else {
        fuzz_arc(data + 1, size - 1U);
    }
    return 0;
}
