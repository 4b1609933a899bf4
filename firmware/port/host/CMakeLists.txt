# imu-sitl: the firmware on the simulated board (host only).
add_library(imu_sitl_host STATIC sitl_board.cpp nmea_generator.cpp com2_endpoints.cpp)
target_link_libraries(imu_sitl_host PUBLIC imufirmware imucore)

add_executable(imu-sitl imu_sitl_main.cpp)
target_link_libraries(imu-sitl PRIVATE imu_sitl_host)
