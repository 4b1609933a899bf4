imu_add_test(test_math SOURCES test_quaternion.cpp test_euler.cpp LIBS imucore_headers)
