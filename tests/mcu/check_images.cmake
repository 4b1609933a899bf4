# Both MCU images exist and pass the size and link checks (which print their flash/RAM use).
foreach(image imu-firmware imu-firmware-qemu)
  foreach(ext elf bin hex map)
    if(NOT EXISTS ${IMAGES_DIR}/${image}.${ext})
      message(FATAL_ERROR "${IMAGES_DIR}/${image}.${ext} missing")
    endif()
  endforeach()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -DELF=${IMAGES_DIR}/imu-firmware.elf
                  -DMAP=${IMAGES_DIR}/imu-firmware.map -DSIZE=arm-none-eabi-size
                  -DNM=arm-none-eabi-nm -DPART=STM32F103C8 -DFLASH_LIMIT=63488 -DRAM_LIMIT=20480 -DNO_DOUBLE=TRUE
                  -P ${CHECK} RESULT_VARIABLE rc1)
execute_process(COMMAND ${CMAKE_COMMAND} -DELF=${IMAGES_DIR}/imu-firmware-qemu.elf
                  -DMAP=${IMAGES_DIR}/imu-firmware-qemu.map -DSIZE=arm-none-eabi-size
                  -DNM=arm-none-eabi-nm -DPART=mps2-an385 -DFLASH_LIMIT=262144 -DRAM_LIMIT=65536
                  -P ${CHECK} RESULT_VARIABLE rc2)
if(NOT rc1 EQUAL 0 OR NOT rc2 EQUAL 0)
  message(FATAL_ERROR "an MCU image failed its checks")
endif()
