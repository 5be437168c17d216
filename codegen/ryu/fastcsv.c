/* Replay's CSV row formatter: Python's repr(float) for each double, byte for byte.
 * Ryu (d2s.c, included so its static d2d is reachable) gives the shortest
 * round-trip digits, which are the digits repr takes (David Gay's dtoa mode 0);
 * the layout below is CPython's format_float_short for 'r' with ADD_DOT_0. */
#include "fastcsv.h"
#include "ryu_d2s.inc"

static char *put_digits(char *p, uint64_t m, int n) {
    int i = n;
    for (; i >= 2; i -= 2) { memcpy(p + i - 2, DIGIT_TABLE + 2 * (m % 100), 2); m /= 100; }  /* Ryu's pairs */
    if (i) p[0] = (char)('0' + (int)m);
    return p + n;
}

static char *put_repr(char *p, double f) {
    const uint64_t bits = double_to_bits(f);
    const bool sign = (bits >> 63) != 0;
    const uint64_t man = bits & ((1ull << DOUBLE_MANTISSA_BITS) - 1);
    const uint32_t ex = (uint32_t)((bits >> DOUBLE_MANTISSA_BITS) & 0x7ffu);
    if (ex == 0x7ffu) {
        if (man) { memcpy(p, "nan", 3); return p + 3; }      /* repr ignores a NaN's sign */
        if (sign) *p++ = '-';
        memcpy(p, "inf", 3); return p + 3;
    }
    if (sign) *p++ = '-';
    if (ex == 0 && man == 0) { memcpy(p, "0.0", 3); return p + 3; }
    floating_decimal_64 v;
    if (!d2d_small_int(man, ex, &v)) v = d2d(man, ex);
    while (v.mantissa % 10 == 0) { v.mantissa /= 10; ++v.exponent; }   /* repr's digits end in 1-9 */
    char dig[20];
    const int nd = (int)decimalLength17(v.mantissa);
    put_digits(dig, v.mantissa, nd);
    const int decpt = v.exponent + nd;            /* value = 0.DIGITS * 10^decpt */
    if (decpt <= -4 || decpt > 16) {
        *p++ = dig[0];
        if (nd > 1) { *p++ = '.'; memcpy(p, dig + 1, (size_t)(nd - 1)); p += nd - 1; }
        int e = decpt - 1;
        *p++ = 'e';
        *p++ = e < 0 ? '-' : '+';
        if (e < 0) e = -e;
        p = put_digits(p, (uint64_t)e, e >= 100 ? 3 : 2);
    } else if (decpt <= 0) {
        *p++ = '0'; *p++ = '.';
        for (int i = 0; i < -decpt; ++i) *p++ = '0';
        memcpy(p, dig, (size_t)nd); p += nd;
    } else if (decpt >= nd) {
        memcpy(p, dig, (size_t)nd); p += nd;
        for (int i = nd; i < decpt; ++i) *p++ = '0';
        *p++ = '.'; *p++ = '0';
    } else {
        memcpy(p, dig, (size_t)decpt); p += decpt;
        *p++ = '.';
        memcpy(p, dig + decpt, (size_t)(nd - decpt)); p += nd - decpt;
    }
    return p;
}

size_t fastcsv_repr(const double *x, size_t n, char *out) {
    char *p = out;
    for (size_t i = 0; i < n; ++i) { p = put_repr(p, x[i]); *p++ = '\n'; }
    return (size_t)(p - out);
}

size_t fastcsv_rows(const double *Y, size_t n, size_t m, int64_t k0, double T, char *out) {
    char *p = out;
    for (size_t i = 0; i < n; ++i) {
        p = put_repr(p, (double)(k0 + (int64_t)i) * T);   /* numpy's arange(k0, k0 + n) * T */
        for (size_t j = 0; j < m; ++j) { *p++ = ','; p = put_repr(p, Y[i * m + j]); }
        *p++ = '\n';
    }
    return (size_t)(p - out);
}

/* Parsing: a strict subset of CSV numbers, correctly rounded like float().  Anything
 * else (spaces, quotes, blank lines, a lone CR, nan/inf, hex, '_', a long cell)
 * returns -1 and replay takes its general path, which names the bad line. */
#include <float.h>
#include <math.h>

static const double POW10[23] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                                 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

static int is_digit(char c) { return c >= '0' && c <= '9'; }

/* One cell [s, e): returns 0 and *v, or -1. */
static int parse_cell(const char *s, const char *e, double *v) {
    if (e - s > FASTCSV_MAX_CELL || s == e) return -1;
    const char *p = s;
    int neg = 0;
    if (*p == '+' || *p == '-') { neg = *p == '-'; ++p; }
    uint64_t m = 0;
    int nd = 0, nsig = 0, scale = 0, dropped = 0;
    for (; p < e && is_digit(*p); ++p, ++nd) {
        if (m || *p != '0') {
            if (nsig < 19) { m = m * 10 + (uint64_t)(*p - '0'); ++nsig; } else { ++scale; dropped = 1; }
        }
    }
    if (p < e && *p == '.') {
        for (++p; p < e && is_digit(*p); ++p, ++nd) {
            if (m || *p != '0') {
                if (nsig < 19) { m = m * 10 + (uint64_t)(*p - '0'); ++nsig; --scale; } else dropped = 1;
            } else --scale;
        }
    }
    if (nd == 0) return -1;
    int ex = 0;
    if (p < e && (*p == 'e' || *p == 'E')) {
        ++p;
        int eneg = 0;
        if (p < e && (*p == '+' || *p == '-')) { eneg = *p == '-'; ++p; }
        if (p == e) return -1;
        for (; p < e; ++p) {
            if (!is_digit(*p)) return -1;
            if (ex < 100000) ex = ex * 10 + (*p - '0');
        }
        if (eneg) ex = -ex;
    }
    if (p != e) return -1;
    const int e10 = ex + scale;
    if (m == 0) { *v = neg ? -0.0 : 0.0; return 0; }
    if (nsig <= 15 && m < (1ull << 53) && e10 >= -22 && e10 <= 22) {   /* Clinger: exact operands */
        double d = (double)m;
        d = e10 < 0 ? d / POW10[-e10] : d * POW10[e10];
        *v = neg ? -d : d;
        return 0;
    }
#if LDBL_MANT_DIG >= 64
    /* Up to 19 digits: m and 10^|e10| are exact in long double, one rounding there; its
     * rounding to double is the correct one unless it lies within 4 long-double ulps
     * of a halfway point between doubles (then strtod decides). */
    static const long double P10L[28] = {1e0L, 1e1L, 1e2L, 1e3L, 1e4L, 1e5L, 1e6L, 1e7L, 1e8L, 1e9L,
        1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L, 1e20L, 1e21L, 1e22L,
        1e23L, 1e24L, 1e25L, 1e26L, 1e27L};
    if (!dropped && e10 >= -27 && e10 <= 27) {
        const long double x = e10 < 0 ? (long double)m / P10L[-e10] : (long double)m * P10L[e10];
        const double d = (double)x;
        const long double r = x - (long double)d;                       /* exact */
        const long double hu = 0.5L * fabsl((long double)nextafter(d, r > 0 ? INFINITY : 0.0) - d);
        if (fabsl(fabsl(r) - hu) > ldexpl(x, -61)) { *v = neg ? -d : d; return 0; }
    }
#endif
    char tmp[FASTCSV_MAX_CELL + 1];
    memcpy(tmp, s, (size_t)(e - s));
    tmp[e - s] = '\0';
    char *end;
    *v = strtod(tmp, &end);                      /* correctly rounded (glibc), as float() */
    return end == tmp + (e - s) ? 0 : -1;
}

long fastcsv_parse(const char *buf, size_t len, size_t ncols, double *out, size_t max_rows) {
    const char *p = buf, *end = buf + len;
    size_t rows = 0;
    while (p < end) {
        if (rows == max_rows) return -1;
        for (size_t c = 0; c < ncols; ++c) {
            const char *s = p;
            while (p < end && *p != ',' && *p != '\n' && *p != '\r') ++p;
            if (p == end) return -1;
            const char stop = c + 1 < ncols ? ',' : '\n';
            const char *cell_end = p;
            if (stop == '\n' && *p == '\r') { if (p + 1 == end || p[1] != '\n') return -1; ++p; }
            if (*p != stop) return -1;
            if (parse_cell(s, cell_end, out + rows * ncols + c)) return -1;
            ++p;
        }
        ++rows;
    }
    return (long)rows;
}
