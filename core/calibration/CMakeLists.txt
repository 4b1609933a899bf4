# Magnetometer calibration. Header-only (firmware): hmc5883l_scale, spike_filter, paper_minmax,
# robust_minmax. Host: the fits, coverage, heading error and the calibration run.
target_sources(imucore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/cal_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ellipsoid_fit.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/heading_error.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/live_session.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mag_calibration.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scale_bias_choice.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sphere_coverage.cpp)
