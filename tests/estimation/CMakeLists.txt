imu_add_test(test_estimation
  SOURCES test_ekf_jacobians.cpp test_ekf.cpp test_baselines.cpp
  LIBS imucore)
# Own executable: it replaces the global operator new/delete.
imu_add_test(test_estimation_noalloc SOURCES test_no_alloc.cpp LIBS imucore_headers)
