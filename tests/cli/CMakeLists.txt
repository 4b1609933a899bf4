# imustation-cli and imu-sitl command lines: param and calibrate end to end against imu-sitl,
# and the rough edges of the other commands (exit codes, messages).
if(TARGET imustation-cli AND TARGET imu-sitl)
  imu_add_test(test_cli_commands
    SOURCES test_cli_rough_edges.cpp test_cli_param_sitl.cpp test_cli_calibrate_sitl.cpp
            ${CMAKE_SOURCE_DIR}/tests/sitl/sitl_client.cpp
    LIBS imucore)
  imu_test_uses_sitl(test_cli_commands)
  target_include_directories(test_cli_commands PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(test_cli_commands PRIVATE IMU_CLI_PATH="$<TARGET_FILE:imustation-cli>")
  add_dependencies(test_cli_commands imustation-cli)
endif()
