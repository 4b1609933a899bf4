target_sources(imucore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/cof.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/date.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/local_frame.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/wmm.cpp)

# The installed data folder seen from the installed programs (../share/imustation), so an
# installed or unpacked package finds its model wherever its root is.
file(RELATIVE_PATH _imu_data_from_bin ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/imustation)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/wmm.cpp TARGET_DIRECTORY imucore
  PROPERTIES COMPILE_DEFINITIONS IMU_RESOURCE_RELATIVE_DIR="${_imu_data_from_bin}")
