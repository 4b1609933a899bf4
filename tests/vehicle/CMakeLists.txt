imu_add_test(test_vehicle
  SOURCES test_vehicle_state.cpp test_parameter_client.cpp test_series_buffer.cpp
          test_param_file.cpp test_param_compare.cpp test_synthetic_source.cpp test_mavlink_adapter.cpp
          test_mavlink_source.cpp test_sample_tap.cpp
          test_link_health.cpp test_calibration_feed.cpp test_param_request.cpp test_writeback.cpp
  LIBS imucore)
# The test-sized soak against imu-sitl --speed 0 (scripts/soak is the long one).
if(TARGET imu-sitl)
  imu_add_test(test_soak SOURCES test_soak_sitl.cpp ${CMAKE_SOURCE_DIR}/tests/sitl/sitl_client.cpp
    LIBS imucore)
  target_include_directories(test_soak PRIVATE ${CMAKE_SOURCE_DIR}/tests/sitl)
  imu_test_uses_sitl(test_soak)
  # The MAVLink source (MavlinkTelemetrySource) and its forwarding port against imu-sitl.
  imu_add_test(test_gs_link SOURCES test_source_sitl.cpp LIBS imucore)
  imu_test_uses_sitl(test_gs_link)
  imu_add_test(test_forward_sitl SOURCES test_forward_sitl.cpp LIBS imucore)
  imu_test_uses_sitl(test_forward_sitl)
  # The guided calibration's write-back against imu-sitl (MAVLink test client from tests/sitl).
  imu_add_test(test_calwizard_sitl
    SOURCES test_writeback_sitl.cpp ${CMAKE_SOURCE_DIR}/tests/sitl/sitl_client.cpp LIBS imucore)
  target_include_directories(test_calwizard_sitl PRIVATE ${CMAKE_SOURCE_DIR}/tests/sitl)
  imu_test_uses_sitl(test_calwizard_sitl)
endif()
