target_sources(imucore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/synthetic_tlog.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tlog_export.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tlog_reader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tlog_recorder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tlog_writer.cpp)
