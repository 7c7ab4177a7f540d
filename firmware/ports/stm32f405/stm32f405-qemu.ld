/* STM32F405 as QEMU 7.2 maps it (hw/arm/stm32f405_soc.c): 1 MiB flash,
 * SRAM at 0x20000000, and no CCM at 0x10000000 (an access there faults), so
 * the stack stays in SRAM. The SRAM region is the real part's 128 KiB: what
 * links here fits the chip. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}
REGION_ALIAS("CPU_RAM", RAM);
INCLUDE stm32f405-sections.ld
