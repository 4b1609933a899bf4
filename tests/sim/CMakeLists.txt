imu_add_test(test_sim SOURCES test_trajectory.cpp test_gy85_model.cpp test_simulator.cpp LIBS imucore)
