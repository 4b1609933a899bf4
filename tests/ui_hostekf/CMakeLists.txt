# The Host EKF dock (issue 7) against imu-sitl: needs the Qt build, imu-sitl and a display
# (./scripts/test runs ctest under xvfb-run; without DISPLAY the offscreen platform is used).
if(NOT TARGET imuui)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
imu_add_test(test_ui_hostekf SOURCES test_host_ekf_panel.cpp LIBS imuui Qt6::Test)
target_include_directories(test_ui_hostekf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../ui)
target_compile_definitions(test_ui_hostekf PRIVATE
  IMU_TEST_SCREENSHOT="${CMAKE_BINARY_DIR}/screenshots/host-ekf.png")
imu_test_uses_sitl(test_ui_hostekf)
