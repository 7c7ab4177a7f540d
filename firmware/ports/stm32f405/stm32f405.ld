/* STM32F405xG silicon: 1 MiB flash at 0x08000000 (aliased at 0 on boot),
 * 128 KiB SRAM (112 + 16) at 0x20000000, 64 KiB CCM at 0x10000000 (CPU only:
 * no DMA). The stack and CPU-only data go to CCM; SRAM keeps what a DMA
 * stream may touch (the UART rings). */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
    CCM   (rw)  : ORIGIN = 0x10000000, LENGTH = 64K
}
REGION_ALIAS("CPU_RAM", CCM);
INCLUDE stm32f405-sections.ld
