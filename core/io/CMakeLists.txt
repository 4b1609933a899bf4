target_sources(imucore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/csv_lines.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/imu_csv.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/resident_memory.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sim_csv.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/text_format.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/thread_name.cpp)
