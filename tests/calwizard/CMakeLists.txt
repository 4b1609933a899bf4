# The guided magnetometer calibration's Qt-free core: live session, JSON, verified write-back.
imu_add_test(test_calwizard
  SOURCES test_live_session.cpp test_cal_json.cpp test_cal_json_counts.cpp test_writeback.cpp
          test_lossy_link.cpp
  LIBS imucore)
target_compile_definitions(test_calwizard PRIVATE
  IMU_CALWIZARD_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

imu_add_test(test_calwizard_cli SOURCES test_cli_json.cpp LIBS imucore)
if(TARGET imustation-cli)
  add_dependencies(test_calwizard_cli imustation-cli)
  target_compile_definitions(test_calwizard_cli PRIVATE IMU_CLI_PATH="$<TARGET_FILE:imustation-cli>")
endif()

# Against the firmware itself (imu-sitl over TCP), when it is built. The MAVLink test client is
# the one tests/sitl uses.
if(TARGET imu-sitl AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../sitl/sitl_client.cpp)
  imu_add_test(test_calwizard_sitl
    SOURCES test_writeback_sitl.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../sitl/sitl_client.cpp
    LIBS imucore)
  target_include_directories(test_calwizard_sitl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../sitl)
  imu_test_uses_sitl(test_calwizard_sitl)
endif()
