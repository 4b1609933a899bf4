# Logs in the GUI (issue 7): recording a live connection, replay of a .tlog, export. Needs the
# Qt build and a display (./scripts/test runs ctest under xvfb-run).
if(NOT TARGET imuui)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
imu_add_test(test_ui_logs SOURCES test_recording.cpp test_replay.cpp LIBS imuui Qt6::Test)
target_compile_definitions(test_ui_logs PRIVATE
  IMU_TEST_REPLAY_SCREENSHOT="${CMAKE_BINARY_DIR}/screenshots/replay.png")
if(TARGET imu-sitl)
  target_compile_definitions(test_ui_logs PRIVATE IMU_SITL_PATH="$<TARGET_FILE:imu-sitl>")
  add_dependencies(test_ui_logs imu-sitl)
endif()
