# The ground station's link layer and MAVLink source against the real firmware (imu-sitl).
if(TARGET imu-sitl)
  imu_add_test(test_gs_link SOURCES test_source_sitl.cpp LIBS imucore)
  target_compile_definitions(test_gs_link PRIVATE IMU_SITL_PATH="$<TARGET_FILE:imu-sitl>")
  add_dependencies(test_gs_link imu-sitl)
endif()
