imu_add_test(test_protocol
  SOURCES test_crc_extra.cpp test_golden_frames.cpp test_messages.cpp test_parser.cpp
  LIBS imucore_headers)
