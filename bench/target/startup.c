/*
 * startup.c - minimal bare-metal start-up for QEMU mps2-an386
 * (Cortex-M4 with single-precision FPU, 32 external IRQs).
 *
 * Reset_Handler:
 *   1. enables the FPU (CPACR CP10/CP11 full access) before any FP code,
 *   2. copies .data from its load address and zeroes .bss,
 *   3. runs static constructors (.preinit_array / .init_array),
 *   4. calls main() and exits through semihosting with main's return value.
 * Any unexpected exception prints a short report and exits with status
 * 128 + exception number (e.g. 131 for HardFault), so QEMU never hangs.
 *
 * Nothing here uses floating point; this file must not be built with
 * options that make the compiler emit FP instructions in integer code.
 */
#include <stdint.h>

#include "semihost.h"

extern uint32_t __stack_top;          /* from the linker script */
extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss;
extern void (*__preinit_array_start[])(void);
extern void (*__preinit_array_end[])(void);
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);

int main(void);
void Reset_Handler(void);
void Default_Handler(void);
void fault_report(const uint32_t *frame);

#define SCB_CPACR (*(volatile uint32_t *)0xE000ED88u)
#define SCB_CFSR  (*(volatile uint32_t *)0xE000ED28u)
#define SCB_HFSR  (*(volatile uint32_t *)0xE000ED2Cu)
#define SCB_MMFAR (*(volatile uint32_t *)0xE000ED34u)
#define SCB_BFAR  (*(volatile uint32_t *)0xE000ED38u)

/* Number of external interrupts on mps2-an386 in QEMU. */
#define N_IRQ 32

typedef void (*vector_t)(void);

__attribute__((section(".isr_vector"), used))
const vector_t __isr_vector[16 + N_IRQ] = {
    (vector_t)(uintptr_t)&__stack_top,  /* 0: initial MSP */
    Reset_Handler,                      /* 1: reset */
    Default_Handler,                    /* 2: NMI */
    Default_Handler,                    /* 3: HardFault */
    Default_Handler,                    /* 4: MemManage */
    Default_Handler,                    /* 5: BusFault */
    Default_Handler,                    /* 6: UsageFault */
    0, 0, 0, 0,                         /* 7-10: reserved */
    Default_Handler,                    /* 11: SVCall */
    Default_Handler,                    /* 12: DebugMonitor */
    0,                                  /* 13: reserved */
    Default_Handler,                    /* 14: PendSV */
    Default_Handler,                    /* 15: SysTick */
    [16 ... 16 + N_IRQ - 1] = Default_Handler,
};

__attribute__((noreturn, used))
void Reset_Handler(void)
{
    uint32_t *src, *dst;
    void (**fn)(void);

    /* 1. FPU: full access to CP10 and CP11, then barriers so that the
     *    following instructions see the new setting. */
    SCB_CPACR |= (0xFu << 20);
    __asm__ volatile("dsb\n\tisb" ::: "memory");

    /* 2. .data and .bss (volatile-free simple loops; no FP registers). */
    for (src = &_sidata, dst = &_sdata; dst < &_edata;) {
        *dst++ = *src++;
    }
    for (dst = &_sbss; dst < &_ebss;) {
        *dst++ = 0;
    }

    /* 3. constructors */
    for (fn = __preinit_array_start; fn < __preinit_array_end; fn++) {
        (*fn)();
    }
    for (fn = __init_array_start; fn < __init_array_end; fn++) {
        (*fn)();
    }

    /* 4. run */
    semihost_exit(main());
}

/* Exception entry pushed r0-r3, r12, lr, pc, xPSR on the stack that was
 * active (MSP or PSP, EXC_RETURN bit 2).  A naked stub hands that pointer
 * to the C reporter before any compiler prologue can move the stack. */
__attribute__((naked, used))
void Default_Handler(void)
{
    __asm__ volatile(
        "tst   lr, #4      \n\t"
        "ite   eq          \n\t"
        "mrseq r0, msp     \n\t"
        "mrsne r0, psp     \n\t"
        "b     fault_report\n\t");
}

__attribute__((noreturn, used))
void fault_report(const uint32_t *frame)
{
    uint32_t ipsr;

    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    ipsr &= 0x1FFu;

    semihost_write0("\n*** unexpected exception ");
    semihost_put_u32(ipsr);
    semihost_write0(" pc=0x");
    semihost_put_hex32(frame[6]);
    semihost_write0(" lr=0x");
    semihost_put_hex32(frame[5]);
    semihost_write0(" CFSR=0x");
    semihost_put_hex32(SCB_CFSR);
    semihost_write0(" HFSR=0x");
    semihost_put_hex32(SCB_HFSR);
    semihost_write0(" MMFAR=0x");
    semihost_put_hex32(SCB_MMFAR);
    semihost_write0(" BFAR=0x");
    semihost_put_hex32(SCB_BFAR);
    semihost_write0("\n");
    semihost_exit(128 + (int)(ipsr & 0x7Fu));
}
