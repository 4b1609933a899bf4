# The Cortex-M3 firmware: both images built and within their part (sizes printed again), and
# the QEMU image's COM2 stream read with the project's own codec. Without the arm toolchain the
# tests skip and say why (scripts/bootstrap installs it).
find_program(IMU_QEMU_ARM qemu-system-arm)
if(IMU_MCU_AVAILABLE)
  add_test(NAME firmware_mcu_images
    COMMAND ${CMAKE_COMMAND} -DIMAGES_DIR=${IMU_MCU_BINARY_DIR}
            -DCHECK=${CMAKE_SOURCE_DIR}/firmware/mcu/check_image.cmake
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_images.cmake)
else()
  add_test(NAME firmware_mcu_images
    COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: arm-none-eabi-g++ not found, MCU images not built (run scripts/bootstrap)")
  set_tests_properties(firmware_mcu_images PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
endif()

imu_add_test(test_mcu_qemu
  SOURCES test_mcu_qemu.cpp ${CMAKE_SOURCE_DIR}/tests/sitl/sitl_client.cpp
  LIBS imucore_headers Threads::Threads)
target_include_directories(test_mcu_qemu PRIVATE ${CMAKE_SOURCE_DIR}/tests/sitl)
# sitl_client's SitlProcess runs IMU_SITL_PATH: here the QEMU launcher, which speaks the same
# options and prints the same "COM2 tcp" line.
target_compile_definitions(test_mcu_qemu PRIVATE
  IMU_SITL_PATH="${CMAKE_SOURCE_DIR}/scripts/firmware-qemu")
if(IMU_MCU_AVAILABLE AND IMU_QEMU_ARM)
  target_compile_definitions(test_mcu_qemu PRIVATE IMU_FIRMWARE_QEMU_ELF="${IMU_MCU_QEMU_ELF}")
  add_dependencies(test_mcu_qemu imu_firmware_mcu)
endif()
