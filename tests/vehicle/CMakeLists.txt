imu_add_test(test_vehicle
  SOURCES test_vehicle_state.cpp test_parameter_client.cpp test_series_buffer.cpp
          test_param_file.cpp test_param_compare.cpp test_synthetic_source.cpp test_mavlink_adapter.cpp
          test_mavlink_source.cpp test_sample_tap.cpp test_host_estimator.cpp
          test_link_health.cpp test_param_request.cpp
  LIBS imucore)
