target_sources(imucore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/cof.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/date.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/local_frame.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/wmm.cpp)
