/*
 * bench.h - measurement-window markers for the insn_count QEMU plugin.
 *
 *   bench_start();   // plugin arms at the first instruction of bench_start
 *   ... code under test ...
 *   bench_stop();    // plugin disarms at the first instruction of bench_stop
 *
 * Both are out-of-line, empty functions (a single "bx lr" each) defined in
 * bench.c, so their cost inside a window is a small constant
 * (bench_start's "bx lr" + the call to bench_stop).  Measure an empty
 * window to get that overhead if you need to subtract it.
 *
 * The calls act as compiler barriers for memory, but not for values kept
 * in registers: feed inputs from memory (volatile, or data read from a
 * file) and store outputs to memory (a volatile sink) so the compiler
 * cannot hoist work out of the window.
 */
#ifndef BENCH_MARKERS_H
#define BENCH_MARKERS_H

#ifdef __cplusplus
extern "C" {
#endif

void bench_start(void);
void bench_stop(void);

#ifdef __cplusplus
}
#endif

#endif /* BENCH_MARKERS_H */
