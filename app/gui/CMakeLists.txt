# imustation: the Qt ground station (widgets in ui/, library imuui).
find_package(Qt6 REQUIRED COMPONENTS Widgets)
add_executable(imustation main.cpp bench.cpp)
target_link_libraries(imustation PRIVATE imuui Qt6::Widgets)
# --demo --demo-target qemu runs the Cortex-M3 image through scripts/firmware-qemu.
if(IMU_MCU_AVAILABLE)
  target_compile_definitions(imustation PRIVATE
    IMU_FIRMWARE_QEMU_SCRIPT="${CMAKE_SOURCE_DIR}/scripts/firmware-qemu"
    IMU_FIRMWARE_QEMU_ELF="${IMU_MCU_QEMU_ELF}")
endif()
