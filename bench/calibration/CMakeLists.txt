imu_add_bench(bench_calibration SOURCES bench_calibration.cpp LIBS imucore GBENCH)
