# GUI tests: need the Qt build (IMU_BUILD_GUI) and a display (./scripts/test runs ctest under
# xvfb-run); without DISPLAY they fall back to the offscreen platform.
if(NOT TARGET imuui)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
imu_add_test(test_ui SOURCES test_main_window.cpp test_widgets.cpp test_demo_window.cpp
             LIBS imuui Qt6::Test)
imu_add_test(test_ui_pixels SERIAL SOURCES test_view3d_pixels.cpp LIBS imuui Qt6::Test)
target_compile_definitions(test_ui PRIVATE
  IMU_TEST_SCREENSHOT="${CMAKE_BINARY_DIR}/screenshots/main-window.png"
  IMU_TEST_SCREENSHOT_SYNTHETIC="${CMAKE_BINARY_DIR}/screenshots/main-window-synthetic.png")
imu_add_test(test_ui_connection SOURCES test_connection_states.cpp LIBS imuui Qt6::Test)
target_compile_definitions(test_ui_connection PRIVATE
  IMU_TEST_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
target_include_directories(test_ui_connection PRIVATE ${CMAKE_SOURCE_DIR}/tests/vehicle)
# The demo test runs the real firmware (skipped when imu-sitl is not in the build).
imu_test_uses_sitl(test_ui)
# `imustation --demo` ended by signals and crashes leaves no imu-sitl behind (issue 15).
if(TARGET imu-sitl)
  imu_add_test(test_demo_lifetime SOURCES test_demo_lifetime.cpp LIBS imucore)
  target_compile_definitions(test_demo_lifetime PRIVATE IMU_GUI_PATH="$<TARGET_FILE:imustation>")
  add_dependencies(test_demo_lifetime imustation imu-sitl)
  if(IMU_MCU_AVAILABLE)
    target_compile_definitions(test_demo_lifetime PRIVATE
      IMU_FIRMWARE_QEMU_ELF="${IMU_MCU_QEMU_ELF}")
  endif()
endif()
# The 3D view's meshes, without a display.
imu_add_test(test_scene_mesh SOURCES test_scene_mesh.cpp LIBS imuui)

# The Host EKF dock (issue 7) against imu-sitl.
imu_add_test(test_ui_hostekf SOURCES test_host_ekf_panel.cpp LIBS imuui Qt6::Test)
target_compile_definitions(test_ui_hostekf PRIVATE
  IMU_TEST_SCREENSHOT="${CMAKE_BINARY_DIR}/screenshots/host-ekf.png")
imu_test_uses_sitl(test_ui_hostekf)

# Logs in the GUI (issue 7): recording a live connection, replay of a .tlog, export.
imu_add_test(test_ui_logs SOURCES test_recording.cpp test_replay.cpp LIBS imuui Qt6::Test)
target_compile_definitions(test_ui_logs PRIVATE
  IMU_TEST_REPLAY_SCREENSHOT="${CMAKE_BINARY_DIR}/screenshots/replay.png")
imu_test_uses_sitl(test_ui_logs)

# The calibration wizard driven end to end against imu-sitl.
imu_add_test(test_ui_wizard
  SOURCES test_calibration_wizard.cpp test_wizard_collect.cpp test_wizard_sitl_cases.cpp
  LIBS imuui Qt6::Test)
target_compile_definitions(test_ui_wizard PRIVATE
  IMU_TEST_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
imu_test_uses_sitl(test_ui_wizard)
