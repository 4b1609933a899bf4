#pragma once
// This process's resident memory (RSS, /proc/self/statm), for benches and soak runs.

namespace imu::io {

// Megabytes (MiB) resident now; 0 where /proc is not available.
double residentMegabytes();

}  // namespace imu::io
