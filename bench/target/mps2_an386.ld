/*
 * mps2_an386.ld - linker script for QEMU "mps2-an386" (Cortex-M4F).
 *
 * QEMU memory map for AN385/AN386 (hw/arm/mps2.c, docs/system/arm/mps2):
 *   0x00000000  4 MiB  ZBT SSRAM1     -> "FLASH": vectors, code, rodata,
 *                                        .data load image (it is RAM in
 *                                        QEMU, used here as if it were ROM)
 *   0x20000000  4 MiB  ZBT SSRAM2/3   -> "RAM": .data, .bss, heap, stack
 *   0x21000000 16 MiB  PSRAM          (unused)
 * VTOR resets to 0, so the vector table sits at 0x00000000.
 */
ENTRY(Reset_Handler)

MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* Stack size; override with -Wl,--defsym=__stack_size=0x...  */
__stack_size = DEFINED(__stack_size) ? __stack_size : 0x10000;

SECTIONS
{
    .isr_vector :
    {
        . = ALIGN(4);
        KEEP(*(.isr_vector))
        . = ALIGN(4);
    } > FLASH

    .text :
    {
        . = ALIGN(4);
        *(.text .text.* .gnu.linkonce.t.*)
        *(.glue_7) *(.glue_7t) *(.vfp11_veneer) *(.v4_bx)
        KEEP(*(.init))
        KEEP(*(.fini))
        . = ALIGN(4);
    } > FLASH

    .rodata :
    {
        . = ALIGN(4);
        *(.rodata .rodata.* .gnu.linkonce.r.*)
        . = ALIGN(4);
    } > FLASH

    .ARM.extab :
    {
        *(.ARM.extab* .gnu.linkonce.armextab.*)
    } > FLASH

    .ARM.exidx :
    {
        __exidx_start = .;
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
        __exidx_end = .;
    } > FLASH

    .preinit_array :
    {
        PROVIDE_HIDDEN(__preinit_array_start = .);
        KEEP(*(.preinit_array*))
        PROVIDE_HIDDEN(__preinit_array_end = .);
    } > FLASH

    .init_array :
    {
        PROVIDE_HIDDEN(__init_array_start = .);
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array*))
        PROVIDE_HIDDEN(__init_array_end = .);
    } > FLASH

    .fini_array :
    {
        PROVIDE_HIDDEN(__fini_array_start = .);
        KEEP(*(SORT(.fini_array.*)))
        KEEP(*(.fini_array*))
        PROVIDE_HIDDEN(__fini_array_end = .);
    } > FLASH

    . = ALIGN(4);
    _sidata = LOADADDR(.data);

    .data :
    {
        . = ALIGN(4);
        _sdata = .;
        *(.data .data.* .gnu.linkonce.d.*)
        . = ALIGN(4);
        _edata = .;
    } > RAM AT > FLASH

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        _sbss = .;
        __bss_start__ = .;
        *(.bss .bss.* .gnu.linkonce.b.*)
        *(COMMON)
        . = ALIGN(4);
        _ebss = .;
        __bss_end__ = .;
    } > RAM

    .heap (NOLOAD) :
    {
        . = ALIGN(8);
        __heap_start = .;
        PROVIDE(end = .);
        PROVIDE(_end = .);
    } > RAM

    __stack_top   = ORIGIN(RAM) + LENGTH(RAM);
    __stack_limit = __stack_top - __stack_size;
    __heap_end    = __stack_limit;
    ASSERT(__heap_start <= __stack_limit, "mps2_an386.ld: RAM overflow (.data+.bss+stack > 4 MiB)")

    /* Debug sections are kept as-is. */
    .ARM.attributes 0 : { KEEP(*(.ARM.attributes)) }
}
