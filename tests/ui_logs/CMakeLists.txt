# Logs in the GUI (issue 7): recording a live connection, replay of a .tlog, export. Needs the
# Qt build and a display (./scripts/test runs ctest under xvfb-run).
if(NOT TARGET imuui)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
imu_add_test(test_ui_logs SOURCES test_recording.cpp test_replay.cpp LIBS imuui Qt6::Test)
target_compile_definitions(test_ui_logs PRIVATE
  IMU_TEST_REPLAY_SCREENSHOT="${CMAKE_BINARY_DIR}/screenshots/replay.png")
imu_test_uses_sitl(test_ui_logs)
