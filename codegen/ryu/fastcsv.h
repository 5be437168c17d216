/* Replay's CSV row formatter (fastcsv.c). */
#include <stddef.h>
#include <stdint.h>
size_t fastcsv_repr(const double *x, size_t n, char *out);
size_t fastcsv_rows(const double *Y, size_t n, size_t m, int64_t k0, double T, char *out);
#define FASTCSV_MAX_CELL 64
long fastcsv_parse(const char *buf, size_t len, size_t ncols, double *out, size_t max_rows);
