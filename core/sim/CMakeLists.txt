target_sources(imucore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/trajectory.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trajectory_translation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trajectory_fastrotation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trajectory_magdisturbance.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trajectory_vibration.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gy85_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gps_fix.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simulator.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simulated_accuracy.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/truth_json.cpp)
