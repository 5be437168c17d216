/*
 * semihost.h - minimal ARM semihosting interface for bare-metal benchmarks
 * running under QEMU (-semihosting-config enable=on,target=native).
 *
 * All calls trap to the host with "BKPT 0xAB" (M-profile convention).
 * None of this is meant to be called inside a measured window: each call is
 * a trap into QEMU and costs a handful of guest instructions plus host time.
 *
 * Printing helpers do not use printf and do not use any floating-point
 * arithmetic (floats are printed as their exact IEEE-754 bit pattern, so the
 * host can compare results bit for bit).
 */
#ifndef BENCH_SEMIHOST_H
#define BENCH_SEMIHOST_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Semihosting operation numbers (ARM semihosting specification). */
#define SH_SYS_OPEN           0x01
#define SH_SYS_CLOSE          0x02
#define SH_SYS_WRITEC         0x03
#define SH_SYS_WRITE0         0x04
#define SH_SYS_WRITE          0x05
#define SH_SYS_READ           0x06
#define SH_SYS_FLEN           0x0C
#define SH_SYS_ERRNO          0x13
#define SH_SYS_EXIT           0x18
#define SH_SYS_EXIT_EXTENDED  0x20

/* Reason codes for SYS_EXIT / SYS_EXIT_EXTENDED. */
#define SH_ADP_Stopped_ApplicationExit     0x20026
#define SH_ADP_Stopped_RunTimeErrorUnknown 0x20023

/* SYS_OPEN modes (index into fopen() mode strings). */
#define SH_OPEN_R    0  /* "r"   */
#define SH_OPEN_RB   1  /* "rb"  */
#define SH_OPEN_RW   2  /* "r+"  */
#define SH_OPEN_RWB  3  /* "r+b" */
#define SH_OPEN_W    4  /* "w"   */
#define SH_OPEN_WB   5  /* "wb"  */
#define SH_OPEN_A    8  /* "a"   */
#define SH_OPEN_AB   9  /* "ab"  */

/* Raw semihosting call: r0 = op, r1 = arg; returns r0. */
long semihost_call(int op, void *arg);

/* ---- console --------------------------------------------------------- */
void semihost_write0(const char *s);          /* NUL-terminated string   */
void semihost_putc(char c);
void semihost_put_u32(uint32_t v);            /* decimal                 */
void semihost_put_i32(int32_t v);             /* decimal, with '-'       */
void semihost_put_u64(uint64_t v);            /* decimal                 */
void semihost_put_i64(int64_t v);             /* decimal, with '-'       */
void semihost_put_hex32(uint32_t v);          /* exactly 8 hex digits    */
void semihost_put_hex64(uint64_t v);          /* exactly 16 hex digits   */

/* Bit patterns of floating-point values (no FP arithmetic involved). */
static inline uint32_t semihost_f32_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}
static inline uint64_t semihost_f64_bits(double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    return u;
}
/* Print a float as 8 hex digits of its bit pattern (e.g. 1.0f -> 3f800000). */
static inline void semihost_put_f32(float f) { semihost_put_hex32(semihost_f32_bits(f)); }

/* Buffer formatting (return pointer to the terminating NUL in buf).
 * buf needs 11 bytes for u32, 12 for i32, 21 for u64, 9/17 for hex32/64. */
char *semihost_fmt_u32(char *buf, uint32_t v);
char *semihost_fmt_i32(char *buf, int32_t v);
char *semihost_fmt_u64(char *buf, uint64_t v);
char *semihost_fmt_hex32(char *buf, uint32_t v);
char *semihost_fmt_hex64(char *buf, uint64_t v);

/* ---- host files (paths relative to QEMU's working directory) ----------- */
int  semihost_open(const char *path, int mode);   /* handle, or -1 */
int  semihost_close(int handle);                  /* 0, or -1      */
long semihost_flen(int handle);                   /* size, or -1   */
/* Return number of bytes transferred (may be short at EOF), or -1. */
long semihost_read(int handle, void *buf, size_t len);
long semihost_write(int handle, const void *buf, size_t len);

/* Read a whole host file into buf.
 * Returns the number of bytes read (== file size), -1 on I/O error, or
 * -2 if the file is larger than max (nothing is silently truncated). */
long semihost_read_file(const char *path, void *buf, size_t max);
/* Create/truncate a host file and write len bytes. Returns len or -1. */
long semihost_write_file(const char *path, const void *buf, size_t len);

/* ---- exit ------------------------------------------------------------ */
/* Terminate the simulation; QEMU exits with `code` (0..255 on the host). */
void semihost_exit(int code) __attribute__((noreturn));

#ifdef __cplusplus
}
#endif

#endif /* BENCH_SEMIHOST_H */
