/*
 * semihost.c - ARM semihosting helpers (see semihost.h).
 */
#include "semihost.h"

long semihost_call(int op, void *arg)
{
    register long r0 __asm__("r0") = op;
    register void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

/* ---- console --------------------------------------------------------- */

void semihost_write0(const char *s)
{
    semihost_call(SH_SYS_WRITE0, (void *)s);
}

void semihost_putc(char c)
{
    semihost_call(SH_SYS_WRITEC, &c);
}

static char *rev_copy(char *dst, const char *tmp, int n)
{
    while (n > 0) {
        *dst++ = tmp[--n];
    }
    *dst = '\0';
    return dst;
}

char *semihost_fmt_u32(char *buf, uint32_t v)
{
    char tmp[10];
    int n = 0;
    do {
        tmp[n++] = (char)('0' + (v % 10u));
        v /= 10u;
    } while (v);
    return rev_copy(buf, tmp, n);
}

char *semihost_fmt_i32(char *buf, int32_t v)
{
    if (v < 0) {
        *buf++ = '-';
        return semihost_fmt_u32(buf, (uint32_t)0 - (uint32_t)v);
    }
    return semihost_fmt_u32(buf, (uint32_t)v);
}

char *semihost_fmt_u64(char *buf, uint64_t v)
{
    char tmp[20];
    int n = 0;
    do {
        tmp[n++] = (char)('0' + (unsigned)(v % 10u));
        v /= 10u;
    } while (v);
    return rev_copy(buf, tmp, n);
}

static char *fmt_hex(char *buf, uint64_t v, int digits)
{
    static const char hex[] = "0123456789abcdef";
    int i;
    for (i = digits - 1; i >= 0; i--) {
        buf[i] = hex[v & 0xFu];
        v >>= 4;
    }
    buf[digits] = '\0';
    return buf + digits;
}

char *semihost_fmt_hex32(char *buf, uint32_t v) { return fmt_hex(buf, v, 8); }
char *semihost_fmt_hex64(char *buf, uint64_t v) { return fmt_hex(buf, v, 16); }

void semihost_put_u32(uint32_t v)
{
    char b[12];
    semihost_fmt_u32(b, v);
    semihost_write0(b);
}

void semihost_put_i32(int32_t v)
{
    char b[12];
    semihost_fmt_i32(b, v);
    semihost_write0(b);
}

void semihost_put_u64(uint64_t v)
{
    char b[21];
    semihost_fmt_u64(b, v);
    semihost_write0(b);
}

void semihost_put_i64(int64_t v)
{
    char b[22];
    if (v < 0) {
        b[0] = '-';
        semihost_fmt_u64(b + 1, (uint64_t)0 - (uint64_t)v);
    } else {
        semihost_fmt_u64(b, (uint64_t)v);
    }
    semihost_write0(b);
}

void semihost_put_hex32(uint32_t v)
{
    char b[9];
    semihost_fmt_hex32(b, v);
    semihost_write0(b);
}

void semihost_put_hex64(uint64_t v)
{
    char b[17];
    semihost_fmt_hex64(b, v);
    semihost_write0(b);
}

/* ---- host files ------------------------------------------------------ */

int semihost_open(const char *path, int mode)
{
    uint32_t blk[3];
    blk[0] = (uint32_t)(uintptr_t)path;
    blk[1] = (uint32_t)mode;
    blk[2] = (uint32_t)strlen(path);
    return (int)semihost_call(SH_SYS_OPEN, blk);
}

int semihost_close(int handle)
{
    uint32_t blk[1];
    blk[0] = (uint32_t)handle;
    return semihost_call(SH_SYS_CLOSE, blk) == 0 ? 0 : -1;
}

long semihost_flen(int handle)
{
    uint32_t blk[1];
    blk[0] = (uint32_t)handle;
    return semihost_call(SH_SYS_FLEN, blk);
}

long semihost_read(int handle, void *buf, size_t len)
{
    uint32_t blk[3];
    long not_read;
    blk[0] = (uint32_t)handle;
    blk[1] = (uint32_t)(uintptr_t)buf;
    blk[2] = (uint32_t)len;
    /* SYS_READ returns the number of bytes NOT read. */
    not_read = semihost_call(SH_SYS_READ, blk);
    if (not_read < 0 || (size_t)not_read > len) {
        return -1;
    }
    return (long)(len - (size_t)not_read);
}

long semihost_write(int handle, const void *buf, size_t len)
{
    uint32_t blk[3];
    long not_written;
    blk[0] = (uint32_t)handle;
    blk[1] = (uint32_t)(uintptr_t)buf;
    blk[2] = (uint32_t)len;
    /* SYS_WRITE returns the number of bytes NOT written. */
    not_written = semihost_call(SH_SYS_WRITE, blk);
    if (not_written < 0 || (size_t)not_written > len) {
        return -1;
    }
    return (long)(len - (size_t)not_written);
}

long semihost_read_file(const char *path, void *buf, size_t max)
{
    int h = semihost_open(path, SH_OPEN_RB);
    long size, got = 0;

    if (h < 0) {
        return -1;
    }
    size = semihost_flen(h);
    if (size < 0) {
        semihost_close(h);
        return -1;
    }
    if ((unsigned long)size > max) {
        semihost_close(h);
        return -2;
    }
    while (got < size) {
        long n = semihost_read(h, (char *)buf + got, (size_t)(size - got));
        if (n <= 0) {
            semihost_close(h);
            return -1;
        }
        got += n;
    }
    semihost_close(h);
    return got;
}

long semihost_write_file(const char *path, const void *buf, size_t len)
{
    int h = semihost_open(path, SH_OPEN_WB);
    size_t done = 0;

    if (h < 0) {
        return -1;
    }
    while (done < len) {
        long n = semihost_write(h, (const char *)buf + done, len - done);
        if (n <= 0) {
            semihost_close(h);
            return -1;
        }
        done += (size_t)n;
    }
    if (semihost_close(h) != 0) {
        return -1;
    }
    return (long)len;
}

/* ---- exit ------------------------------------------------------------ */

void semihost_exit(int code)
{
    if (code == 0) {
        /* AArch32 SYS_EXIT: r1 is the reason code itself; ApplicationExit
         * means "success" (QEMU exits with status 0). */
        semihost_call(SH_SYS_EXIT, (void *)(uintptr_t)SH_ADP_Stopped_ApplicationExit);
    } else {
        /* SYS_EXIT_EXTENDED carries an exit status: block {reason, code}. */
        uint32_t blk[2];
        blk[0] = SH_ADP_Stopped_ApplicationExit;
        blk[1] = (uint32_t)code;
        semihost_call(SH_SYS_EXIT_EXTENDED, blk);
        /* Host without SYS_EXIT_EXTENDED: any other reason -> status 1. */
        semihost_call(SH_SYS_EXIT, (void *)(uintptr_t)SH_ADP_Stopped_RunTimeErrorUnknown);
    }
    for (;;) {
        __asm__ volatile("wfi");
    }
}
