imu_add_test(test_geo
  SOURCES test_wmm_noaa.cpp test_wmm_lookup.cpp test_cof.cpp test_date.cpp test_local_frame.cpp
          test_cli_wmm.cpp
  LIBS imucore)
target_compile_definitions(test_geo PRIVATE
  IMU_GEO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
if(TARGET imustation-cli)
  add_dependencies(test_geo imustation-cli)
  target_compile_definitions(test_geo PRIVATE IMU_CLI_PATH="$<TARGET_FILE:imustation-cli>")
endif()
