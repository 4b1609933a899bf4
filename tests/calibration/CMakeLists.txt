# core/calibration: the paper's min/max, the ellipsoid fit, coverage and verdicts, the wizard's
# Qt-free live session and the calibration JSON file.
imu_add_test(test_calibration
  SOURCES test_paper_minmax.cpp test_ellipsoid_fit.cpp test_coverage.cpp test_mag_quality.cpp
          test_sim_end_to_end.cpp test_live_session.cpp test_cal_json.cpp test_cal_json_counts.cpp
  LIBS imucore)
target_compile_definitions(test_calibration PRIVATE
  IMU_CALIBRATION_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# imustation-cli magcal, also on the wizard's JSON export (magcal --in cal.json).
imu_add_test(test_magcal_cli SOURCES test_cli_magcal.cpp test_cli_json.cpp LIBS imucore)
if(TARGET imustation-cli)
  add_dependencies(test_magcal_cli imustation-cli)
  target_compile_definitions(test_magcal_cli PRIVATE IMU_CLI_PATH="$<TARGET_FILE:imustation-cli>")
endif()
