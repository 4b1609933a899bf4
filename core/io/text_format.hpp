#pragma once
// printf-style formatting that appends to a std::string and grows it as needed: a value of any
// size (a time of 1e300 s prints 300 digits with "%.6f") is written whole, never cut or
// overflowing a fixed buffer.
#include <string>

namespace imu::io {

void appendFormatted(std::string& out, const char* format, ...)
    __attribute__((format(printf, 2, 3)));

}  // namespace imu::io
