imu_add_test(test_estimation
  SOURCES test_ekf_jacobians.cpp test_ekf.cpp test_ekf_structured.cpp test_baselines.cpp
          test_accuracy_table.cpp test_ekf_glitch.cpp test_ekf_wrong_start.cpp
          test_strapdown_low_pass.cpp test_ekf_heading_tilt.cpp
          test_reference_frames.cpp test_ekf_gyro_timing.cpp
  LIBS imucore)
target_include_directories(test_estimation PRIVATE ${CMAKE_SOURCE_DIR}/tests)
# The simulator's hard profiles through the EKF (bounds on the max error; some fail until the
# estimator handles them). Own executable so they do not hide the unit tests' verdict.
imu_add_test(test_estimation_profiles SOURCES test_sim_profiles.cpp LIBS imucore)
# Own executable: it replaces the global operator new/delete.
imu_add_test(test_estimation_noalloc SOURCES test_no_alloc.cpp LIBS imucore_headers)
# Runs the built imustation-cli (bad input, exit codes).
if(TARGET imustation-cli)
  imu_add_test(test_estimation_cli SOURCES test_cli_ekf.cpp LIBS imucore_headers)
  target_compile_definitions(test_estimation_cli PRIVATE IMU_CLI_PATH="$<TARGET_FILE:imustation-cli>")
  add_dependencies(test_estimation_cli imustation-cli)
endif()
