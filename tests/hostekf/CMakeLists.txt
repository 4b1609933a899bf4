# The host EKF (core/hostekf): the firmware's estimator on RAW_IMU counts, over a log and live
# beside a vehicle. (Against imu-sitl: tests/sitl SitlHostEkf, tests/log LogSitl.HostEkf*.)
imu_add_test(test_hostekf SOURCES test_host_ekf.cpp test_host_estimator.cpp LIBS imucore)
# TempDir from the log tests.
target_include_directories(test_hostekf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../log)
