imu_add_test(test_io SOURCES test_imu_csv.cpp LIBS imucore)
