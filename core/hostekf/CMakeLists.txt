# The host EKF: the firmware's estimator on the ground station (host_ekf.hpp), over a log
# (host_ekf_replay) and live beside the vehicle's attitude (host_estimator). Above log/ and
# vehicle/, which it reads.
target_sources(imucore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/host_ekf_replay.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/host_estimator.cpp)
