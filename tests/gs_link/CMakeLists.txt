# The ground station's link layer and MAVLink source against the real firmware (imu-sitl).
if(TARGET imu-sitl)
  imu_add_test(test_gs_link SOURCES test_source_sitl.cpp LIBS imucore)
  imu_test_uses_sitl(test_gs_link)
  imu_add_test(test_forward_sitl SOURCES test_forward_sitl.cpp LIBS imucore)
  imu_test_uses_sitl(test_forward_sitl)
endif()
