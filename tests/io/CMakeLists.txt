imu_add_test(test_io SOURCES test_imu_csv.cpp test_csv_writer_extremes.cpp LIBS imucore)
