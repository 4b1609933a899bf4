target_sources(imucore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/calibration_feed.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/calibration_writeback.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_adapter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_calibration_transport.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_telemetry_source.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/message_stats.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/param_compare.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/param_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/param_request.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/recording_session.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/parameter_client.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/series_buffer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/series_store.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/soak.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/synthetic_source.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/vehicle.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_state.cpp)
