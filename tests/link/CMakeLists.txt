imu_add_test(test_link
  SOURCES test_link_spec.cpp test_byte_queue.cpp test_pty_link.cpp test_tcp_link.cpp
          test_udp_link.cpp test_baud_probe.cpp test_port_watcher.cpp test_link_stats.cpp
          test_link_failure.cpp test_mavlink_forwarder.cpp
          test_link_spec_lossy.cpp test_lossy_link.cpp
  LIBS imucore)
