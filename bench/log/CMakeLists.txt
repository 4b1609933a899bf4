imu_add_bench(bench_log SOURCES bench_log.cpp LIBS imucore)
