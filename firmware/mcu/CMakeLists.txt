# The firmware for Cortex-M3 targets, cross-compiled with cmake/toolchain-arm-none-eabi.cmake.
# The host build configures this as its own project into build/firmware/ (firmware/CMakeLists.txt),
# so the host build stays a host build.
#   imu-firmware       STM32F103C8 "Blue Pill" (.elf, .bin, .hex); must fit 64 KB flash, 20 KB RAM
#   imu-firmware-qemu  QEMU mps2-an385, the GY-85 and u-blox simulated in-process
cmake_minimum_required(VERSION 3.25)
project(imu_firmware_mcu LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

get_filename_component(IMU_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(EIGEN3_INCLUDE_DIR /usr/include/eigen3 CACHE PATH "Eigen headers (header-only, used as-is)")
set(IMU_MCU_OPT -Os CACHE STRING "Optimisation for the MCU images (-Os: -O2 does not fit the STM32F103C8)")
option(IMU_WERROR "Treat warnings as errors" OFF)

# Every file of the images is compiled with the firmware's rules: no exceptions, no RTTI,
# Eigen must not allocate, no thread-safe statics (no OS), each function in its own section.
add_library(imu_mcu_flags INTERFACE)
target_compile_options(imu_mcu_flags INTERFACE
  ${IMU_MCU_OPT} -g -Wall -Wextra
  $<$<BOOL:${IMU_WERROR}>:-Werror>
  -ffunction-sections -fdata-sections -fno-common -fno-math-errno
  -fno-unwind-tables -fno-asynchronous-unwind-tables
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>)
target_compile_definitions(imu_mcu_flags INTERFACE
  EIGEN_NO_MALLOC EIGEN_NO_DEBUG NDEBUG EIGEN_DONT_VECTORIZE IMU_FIRMWARE_MCU)
target_include_directories(imu_mcu_flags INTERFACE ${IMU_ROOT}/firmware ${IMU_ROOT}/core)
target_include_directories(imu_mcu_flags SYSTEM INTERFACE ${EIGEN3_INCLUDE_DIR})
target_link_options(imu_mcu_flags INTERFACE
  -Wl,--gc-sections -Wl,--print-memory-usage -Wl,-L${IMU_ROOT}/firmware/port/cortexm)

# imu_mcu_image(TARGET SOURCES... LINKER_SCRIPT ld FLASH bytes RAM bytes PART name [NO_DOUBLE])
# NO_DOUBLE: the image must link no soft double-precision routine (flash it cannot spare).
function(imu_mcu_image target)
  cmake_parse_arguments(ARG "NO_DOUBLE" "LINKER_SCRIPT;FLASH;RAM;PART" "SOURCES" ${ARGN})
  add_executable(${target} ${ARG_SOURCES} ${IMU_ROOT}/firmware/port/cortexm/runtime.cpp
                           ${IMU_ROOT}/firmware/port/cortexm/libm_trig.cpp)
  set_target_properties(${target} PROPERTIES SUFFIX .elf LINK_DEPENDS
    "${ARG_LINKER_SCRIPT};${IMU_ROOT}/firmware/port/cortexm/sections.ld")
  target_link_libraries(${target} PRIVATE imu_mcu_flags)
  target_link_options(${target} PRIVATE -T${ARG_LINKER_SCRIPT}
                      -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${target}> $<TARGET_FILE_DIR:${target}>/${target}.bin
    COMMAND ${CMAKE_OBJCOPY} -O ihex $<TARGET_FILE:${target}> $<TARGET_FILE_DIR:${target}>/${target}.hex
    COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:${target}> -DMAP=$<TARGET_FILE_DIR:${target}>/${target}.map
            -DSIZE=${CMAKE_SIZE} -DNM=${CMAKE_NM} -DPART=${ARG_PART}
            -DFLASH_LIMIT=${ARG_FLASH} -DRAM_LIMIT=${ARG_RAM} -DNO_DOUBLE=${ARG_NO_DOUBLE}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_image.cmake
    VERBATIM)
endfunction()

imu_mcu_image(imu-firmware-qemu
  SOURCES ${IMU_ROOT}/firmware/port/qemu/main.cpp
  LINKER_SCRIPT ${IMU_ROOT}/firmware/port/qemu/mps2_an385.ld
  FLASH 262144 RAM 65536 PART "QEMU mps2-an385")

if(EXISTS ${IMU_ROOT}/firmware/port/stm32f1/main.cpp)
  # 64 KB flash of which the last two 1 KB pages hold the parameters; 20 KB RAM.
  imu_mcu_image(imu-firmware
    SOURCES ${IMU_ROOT}/firmware/port/stm32f1/main.cpp
    LINKER_SCRIPT ${IMU_ROOT}/firmware/port/stm32f1/stm32f103c8.ld
    FLASH 63488 RAM 20480 PART "STM32F103C8, 64 KB flash less 2 KB parameters" NO_DOUBLE)
endif()
