imu_add_test(test_firmware
  SOURCES test_drivers.cpp test_nmea.cpp test_nmea_out_of_range.cpp test_param_storage.cpp
    test_host_port.cpp test_nmea_captures.cpp test_attitude_recovery_fuzz.cpp test_float_trig.cpp
    test_cycle_skip.cpp
  LIBS imufirmware)
# The EKF regression test replays the fuzz seeds (fuzz/corpus/ekf/) with the fuzz target's own
# decoder.
target_include_directories(test_firmware PRIVATE ${CMAKE_SOURCE_DIR}/fuzz)
target_compile_definitions(test_firmware PRIVATE
  IMU_NMEA_CAPTURES="${CMAKE_CURRENT_SOURCE_DIR}/data"
  IMU_FUZZ_EKF_CORPUS="${CMAKE_SOURCE_DIR}/fuzz/corpus/ekf"
  IMU_FUZZ_EKF_KNOWN="${CMAKE_SOURCE_DIR}/fuzz/known/ekf_recovery")

# The portable firmware headers must compile without exceptions and RTTI (the bare-metal build).
add_library(firmware_portability_check STATIC portability_check.cpp)
target_link_libraries(firmware_portability_check PRIVATE imufirmware)
target_compile_options(firmware_portability_check PRIVATE -fno-exceptions -fno-rtti)
target_compile_definitions(firmware_portability_check PRIVATE EIGEN_NO_MALLOC)
add_dependencies(test_firmware firmware_portability_check)

# Nothing outside firmware/port/host may use the OS, the heap, exceptions or host-only headers.
add_test(NAME firmware_portable_sources
  COMMAND ${CMAKE_COMMAND} -DFIRMWARE_DIR=${CMAKE_SOURCE_DIR}/firmware
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_portable_sources.cmake)
