find_package(PkgConfig REQUIRED)
pkg_check_modules(SERIALPORT REQUIRED IMPORTED_TARGET libserialport)

target_sources(imucore PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/baud_probe.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/byte_queue.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fd_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/link.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/link_factory.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/link_failure.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/link_runner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/link_spec.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/link_stats.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lossy_link.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_forwarder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_monitor.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/port_watcher.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/replay_link.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/serial_access.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/serial_link.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/serial_ports.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tcp_link.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/termios_port.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/udp_link.cpp)
target_link_libraries(imucore PUBLIC PkgConfig::SERIALPORT)
