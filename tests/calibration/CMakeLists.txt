imu_add_test(test_calibration
  SOURCES test_paper_minmax.cpp test_ellipsoid_fit.cpp test_coverage.cpp test_mag_quality.cpp
          test_sim_end_to_end.cpp
  LIBS imucore)

imu_add_test(test_magcal_cli SOURCES test_cli_magcal.cpp LIBS imucore)
if(TARGET imustation-cli)
  add_dependencies(test_magcal_cli imustation-cli)
  target_compile_definitions(test_magcal_cli PRIVATE IMU_CLI_PATH="$<TARGET_FILE:imustation-cli>")
endif()
