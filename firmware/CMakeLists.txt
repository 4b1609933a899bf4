# imufirmware: the portable, header-only firmware (HAL interfaces, drivers, NMEA, storage) plus the
# host port headers under port/host/ (the only place allowed to use the OS).
add_library(imufirmware INTERFACE)
target_include_directories(imufirmware INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imufirmware INTERFACE imucore_headers)

# The host port's executables (imu-sitl).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/port/host/CMakeLists.txt)
  add_subdirectory(port/host)
endif()
