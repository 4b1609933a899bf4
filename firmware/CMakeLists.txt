# imufirmware: the portable, header-only firmware (HAL interfaces, drivers, NMEA, storage) plus the
# host port headers under port/host/ (the only place allowed to use the OS).
add_library(imufirmware INTERFACE)
target_include_directories(imufirmware INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imufirmware INTERFACE imucore_headers)

# The host port's executables (imu-sitl).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/port/host/CMakeLists.txt)
  add_subdirectory(port/host)
endif()

# The Cortex-M3 images (firmware/mcu), cross-compiled as a project of their own into
# build/firmware/ so the host build stays a host build. Needs Debian's gcc-arm-none-eabi,
# libnewlib-arm-none-eabi and libstdc++-arm-none-eabi-newlib (scripts/bootstrap installs them).
option(IMU_BUILD_MCU "Build the Cortex-M3 firmware images (STM32F103C8, QEMU mps2-an385)" ON)
find_program(IMU_ARM_GXX arm-none-eabi-g++)
set(IMU_MCU_BINARY_DIR ${CMAKE_BINARY_DIR}/firmware)
if(IMU_BUILD_MCU AND IMU_ARM_GXX)
  include(ExternalProject)
  set(IMU_MCU_JOBS 2 CACHE STRING "Parallel jobs for the MCU build (the machine is shared)")
  get_target_property(_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  list(GET _eigen_include 0 _eigen_include)
  ExternalProject_Add(imu_firmware_mcu
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/mcu
    BINARY_DIR ${IMU_MCU_BINARY_DIR}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_SOURCE_DIR}/cmake/toolchain-arm-none-eabi.cmake
               -DEIGEN3_INCLUDE_DIR=${_eigen_include} -DIMU_WERROR=${IMU_WERROR}
    BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> -j ${IMU_MCU_JOBS}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${IMU_MCU_BINARY_DIR}/imu-firmware.elf ${IMU_MCU_BINARY_DIR}/imu-firmware-qemu.elf)
  set(IMU_MCU_QEMU_ELF ${IMU_MCU_BINARY_DIR}/imu-firmware-qemu.elf PARENT_SCOPE)
  set(IMU_MCU_BINARY_DIR ${IMU_MCU_BINARY_DIR} PARENT_SCOPE)
  set(IMU_MCU_AVAILABLE ON PARENT_SCOPE)
else()
  set(IMU_MCU_AVAILABLE OFF PARENT_SCOPE)
  if(IMU_BUILD_MCU)
    message(STATUS "arm-none-eabi-g++ not found: the MCU firmware images are not built "
                   "(scripts/bootstrap installs gcc-arm-none-eabi)")
  endif()
endif()
