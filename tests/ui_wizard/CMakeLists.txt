# The calibration wizard driven end to end against imu-sitl (needs the Qt build and imu-sitl;
# ./scripts/test runs ctest under xvfb-run, without DISPLAY the offscreen platform is used).
if(NOT TARGET imuui)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
imu_add_test(test_ui_wizard
  SOURCES test_calibration_wizard.cpp test_wizard_collect.cpp test_wizard_sitl_cases.cpp
  LIBS imuui Qt6::Test)
target_include_directories(test_ui_wizard PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../ui)
target_compile_definitions(test_ui_wizard PRIVATE
  IMU_TEST_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
imu_test_uses_sitl(test_ui_wizard)
