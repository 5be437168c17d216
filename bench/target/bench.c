/*
 * bench.c - marker functions whose addresses the insn_count plugin watches.
 * Kept in their own translation unit; noinline/noipa/used stop the compiler
 * (including with LTO) from inlining, cloning or dropping them.
 */
#include "bench.h"

#if defined(__has_attribute)
#if __has_attribute(noipa)
#define BENCH_NOIPA __attribute__((noipa))
#endif
#endif
#ifndef BENCH_NOIPA
#define BENCH_NOIPA
#endif

__attribute__((noinline, used)) BENCH_NOIPA void bench_start(void)
{
    __asm__ volatile("" ::: "memory");
}

__attribute__((noinline, used)) BENCH_NOIPA void bench_stop(void)
{
    __asm__ volatile("" ::: "memory");
}
