if(TARGET imu_sitl_host)
  imu_add_bench(bench_firmware_loop SOURCES bench_firmware_loop.cpp LIBS imu_sitl_host)
endif()

# The firmware's cost on the Cortex-M3 target: the QEMU image's EKF_INSN / CYC_INSN over a
# minute of tumble (scripts/bench-firmware prints the image sizes next to it).
if(IMU_MCU_AVAILABLE)
  imu_add_bench(bench_firmware_qemu
    SOURCES bench_firmware_qemu.cpp ${CMAKE_SOURCE_DIR}/tests/sitl/sitl_client.cpp
    LIBS imucore_headers Threads::Threads)
  target_include_directories(bench_firmware_qemu PRIVATE ${CMAKE_SOURCE_DIR}/tests/sitl)
  target_compile_definitions(bench_firmware_qemu PRIVATE
    IMU_SITL_PATH="${CMAKE_SOURCE_DIR}/scripts/firmware-qemu"
    IMU_FIRMWARE_QEMU_ELF="${IMU_MCU_QEMU_ELF}")
  add_dependencies(bench_firmware_qemu imu_firmware_mcu)
endif()
