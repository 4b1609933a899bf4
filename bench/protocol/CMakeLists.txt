imu_add_bench(bench_protocol SOURCES bench_protocol.cpp LIBS imucore_headers GBENCH)
