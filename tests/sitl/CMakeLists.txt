# End-to-end tests of the firmware through imu-sitl (TCP and pty), and in-process board tests.
if(TARGET imu-sitl)
  imu_add_test(test_sitl
    SOURCES sitl_client.cpp test_sitl_end_to_end.cpp test_sitl_board.cpp
            test_sitl_attitude_glitch.cpp test_sitl_host_ekf.cpp test_sitl_gps_captures.cpp
    LIBS imu_sitl_host)
  imu_test_uses_sitl(test_sitl)
  target_compile_definitions(test_sitl PRIVATE
    IMU_NMEA_CAPTURES="${CMAKE_SOURCE_DIR}/tests/firmware/data")
endif()
