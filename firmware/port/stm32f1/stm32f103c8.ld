/* STM32F103C8 ("Blue Pill"): 64 KB flash at 0x08000000, of which the last two 1 KB pages
   (0x0800F800) hold the parameters (two copies, firmware/storage); 20 KB SRAM. */
MEMORY
{
  FLASH  (rx)  : ORIGIN = 0x08000000, LENGTH = 62K
  PARAMS (r)   : ORIGIN = 0x0800F800, LENGTH = 2K
  RAM    (rwx) : ORIGIN = 0x20000000, LENGTH = 20K
}
STACK_SIZE = 4K;
INCLUDE sections.ld
