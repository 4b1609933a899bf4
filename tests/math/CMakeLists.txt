imu_add_test(test_math SOURCES test_quaternion.cpp test_euler.cpp test_units.cpp LIBS imucore_headers)
