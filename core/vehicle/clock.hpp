#pragma once
// One monotonic clock for the host side: seconds since the first call in this process.
#include <chrono>

namespace imu::vehicle {

inline double monotonicSeconds() {
    using Clock = std::chrono::steady_clock;
    static const Clock::time_point start = Clock::now();
    return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace imu::vehicle
