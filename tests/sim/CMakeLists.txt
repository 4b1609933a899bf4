imu_add_test(test_sim SOURCES test_trajectory.cpp test_hurt_profiles.cpp test_gy85_model.cpp test_simulator.cpp
  LIBS imucore)

if(TARGET imustation-cli)
  imu_add_test(test_sim_cli SOURCES test_cli_simulate.cpp LIBS imucore)
  target_compile_definitions(test_sim_cli PRIVATE IMU_CLI_PATH="$<TARGET_FILE:imustation-cli>")
  add_dependencies(test_sim_cli imustation-cli)
endif()
