#pragma once
// The named series the ground station records (one ring buffer each), safe to write from the
// link thread and read from the GUI thread. Values are SI; views scale for display.
#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "vehicle/series_buffer.hpp"

namespace imu::vehicle {

// Series names written by Vehicle. Each is "<group>.<axis>".
namespace series {
inline constexpr const char* kRoll = "euler.roll";
inline constexpr const char* kPitch = "euler.pitch";
inline constexpr const char* kYaw = "euler.yaw";
inline constexpr const char* kRateX = "rate.x";
inline constexpr const char* kRateY = "rate.y";
inline constexpr const char* kRateZ = "rate.z";
inline constexpr const char* kAccelX = "accel.x";
inline constexpr const char* kAccelY = "accel.y";
inline constexpr const char* kAccelZ = "accel.z";
inline constexpr const char* kGyroX = "gyro.x";
inline constexpr const char* kGyroY = "gyro.y";
inline constexpr const char* kGyroZ = "gyro.z";
inline constexpr const char* kMagX = "mag.x";
inline constexpr const char* kMagY = "mag.y";
inline constexpr const char* kMagZ = "mag.z";
inline constexpr const char* kMagRawX = "magraw.x";
inline constexpr const char* kMagRawY = "magraw.y";
inline constexpr const char* kMagRawZ = "magraw.z";
inline constexpr const char* kBiasX = "bias.x";
inline constexpr const char* kBiasY = "bias.y";
inline constexpr const char* kBiasZ = "bias.z";
}  // namespace series

class SeriesStore {
  public:
    // capacity: samples kept per series (60 s at 1 kHz by default).
    explicit SeriesStore(std::size_t capacityPerSeries = 60000);

    void append(const std::string& name, double t, double value);
    // Several values at one time under one lock (names and values in step).
    void append(const char* const* names, const double* values, std::size_t n, double t);

    // Copies [t0, t1] of one series (decimated to about maxPoints); false when unknown.
    bool copyWindow(const std::string& name, double t0, double t1, std::size_t maxPoints,
                    std::vector<SeriesPoint>& out) const;
    double newestTime() const;
    std::size_t size(const std::string& name) const;
    std::vector<std::string> names() const;
    void clear();

  private:
    SeriesBuffer& bufferLocked(const std::string& name);
    std::size_t capacity_;
    mutable std::mutex mutex_;
    std::map<std::string, SeriesBuffer, std::less<>> buffers_;
    double newest_ = 0;
};

}  // namespace imu::vehicle
