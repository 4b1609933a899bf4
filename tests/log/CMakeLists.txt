imu_add_test(test_log
  SOURCES test_tlog_io.cpp test_tlog_damage.cpp test_replay_link.cpp test_export.cpp
          test_kill_record.cpp test_export_extremes.cpp
  LIBS imucore)

# Against the real firmware (imu-sitl) and the CLI.
if(TARGET imu-sitl)
  imu_add_test(test_log_sitl SOURCES test_log_sitl.cpp test_reconnect_record.cpp LIBS imucore)
  imu_test_uses_sitl(test_log_sitl)
  target_compile_definitions(test_log_sitl PRIVATE IMU_CLI_PATH="$<TARGET_FILE:imustation-cli>")
  add_dependencies(test_log_sitl imustation-cli)
endif()
