target_sources(imucore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/filter_runner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/accuracy.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reference_frames.cpp)
