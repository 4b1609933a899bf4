imu_add_test(test_calibration
  SOURCES test_paper_minmax.cpp test_ellipsoid_fit.cpp test_coverage.cpp test_mag_quality.cpp
  LIBS imucore)
