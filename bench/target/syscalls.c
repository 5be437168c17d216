/*
 * syscalls.c - the few newlib system-call stubs a bare-metal benchmark
 * needs, routed to semihosting where it makes sense.  Anything not defined
 * here falls back to libnosys (returns an error).
 *
 *   _exit   -> semihost_exit (so exit()/abort()/assert() terminate QEMU)
 *   _write  -> fd 1/2 go to the semihosting console (printf works, slowly)
 *   _sbrk   -> heap between the end of .bss and the bottom of the stack
 */
#include <errno.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/stat.h>

#include "semihost.h"

extern char __heap_start[];   /* linker script */
extern char __heap_end[];

void _exit(int code) __attribute__((noreturn));
void _exit(int code)
{
    semihost_exit(code);
}

int _write(int fd, const char *buf, int len);
int _write(int fd, const char *buf, int len)
{
    char chunk[65];
    int done = 0;

    if (fd != 1 && fd != 2) {
        errno = EBADF;
        return -1;
    }
    while (done < len) {
        int n = 0;
        while (n < 64 && done + n < len) {
            chunk[n] = buf[done + n];
            n++;
        }
        chunk[n] = '\0';
        semihost_write0(chunk);
        done += n;
    }
    return len;
}

void *_sbrk(ptrdiff_t incr);
void *_sbrk(ptrdiff_t incr)
{
    static char *brk = __heap_start;
    char *prev = brk;

    if (incr > __heap_end - brk || incr < __heap_start - brk) {
        errno = ENOMEM;
        return (void *)-1;
    }
    brk += incr;
    return prev;
}

int _close(int fd);
int _close(int fd)
{
    (void)fd;
    return -1;
}

int _fstat(int fd, struct stat *st);
int _fstat(int fd, struct stat *st)
{
    (void)fd;
    st->st_mode = S_IFCHR;
    return 0;
}

int _isatty(int fd);
int _isatty(int fd)
{
    return fd >= 0 && fd <= 2;
}

int _lseek(int fd, int off, int whence);
int _lseek(int fd, int off, int whence)
{
    (void)fd;
    (void)off;
    (void)whence;
    return 0;
}

int _read(int fd, char *buf, int len);
int _read(int fd, char *buf, int len)
{
    (void)fd;
    (void)buf;
    (void)len;
    return 0;
}
