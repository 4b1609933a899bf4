/* QEMU mps2-an385: SSRAM1 at 0 holds the image (-kernel), SSRAM2 at 0x20000000 the data.
   The machine has 4 MB of each; we give the image the room a larger part would have. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 64K
}
STACK_SIZE = 8K;
INCLUDE sections.ld
