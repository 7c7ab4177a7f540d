/* Sections of an STM32F405 image; included by stm32f405.ld (silicon) or
 * stm32f405-qemu.ld, which define the MEMORY regions and CPU_RAM: the region
 * for the stack and CPU-only data (.ccm). */
ENTRY(Reset_Handler)

STACK_SIZE = 8K;

SECTIONS
{
    .isr_vector : ALIGN(4)
    {
        KEEP(*(.isr_vector))
    } > FLASH

    .text : ALIGN(4)
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
        __init_array_start = .;
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array))
        __init_array_end = .;
        . = ALIGN(4);
    } > FLASH

    .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

    _sidata = LOADADDR(.data);
    .data : ALIGN(4)
    {
        _sdata = .;
        *(.data .data.*)
        . = ALIGN(4);
        _edata = .;
    } > RAM AT > FLASH

    .bss (NOLOAD) : ALIGN(4)
    {
        _sbss = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        _ebss = .;
    } > RAM AT > RAM /* own segment: a loader must not zero-fill it into flash */

    /* zeroed by startup; .ccm sections only (never a DMA target) */
    .ccm (NOLOAD) : ALIGN(4)
    {
        _sccm = .;
        *(.ccm .ccm.*)
        . = ALIGN(4);
        _eccm = .;
    } > CPU_RAM

    .stack (NOLOAD) : ALIGN(8)
    {
        . = . + STACK_SIZE;
        _estack = .;
    } > CPU_RAM

    /DISCARD/ : { *(.ARM.attributes) }
}
