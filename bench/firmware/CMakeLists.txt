if(TARGET imu_sitl_host)
  imu_add_bench(bench_firmware_loop SOURCES bench_firmware_loop.cpp LIBS imu_sitl_host)
endif()
