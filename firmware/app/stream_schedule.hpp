#pragma once
// Which telemetry message is due when. Each stream has an interval (0 = off) and a due time;
// a stream that fell behind (link stalled, rate raised) restarts from now instead of bursting.
#include <cstdint>

namespace imu::fw::app {

enum class Stream : uint8_t {
    Heartbeat,
    SysStatus,
    Attitude,
    AttitudeQuaternion,
    RawImu,
    ScaledImu,
    Count
};
inline constexpr int kStreamCount = static_cast<int>(Stream::Count);

class StreamSchedule {
  public:
    void setInterval(Stream s, uint32_t intervalUs) {
        Slot& slot = slots_[static_cast<int>(s)];
        if (slot.intervalUs == intervalUs) return;
        slot.intervalUs = intervalUs;
        slot.restart = true;
    }
    // Hz to interval (0 Hz = off).
    void setRate(Stream s, float hz) {
        setInterval(s, hz > 0.0f ? static_cast<uint32_t>(1e6f / hz + 0.5f) : 0u);
    }
    uint32_t interval(Stream s) const { return slots_[static_cast<int>(s)].intervalUs; }

    // True when the stream is due at `nowUs`; the next due time is advanced.
    bool due(Stream s, uint64_t nowUs) {
        Slot& slot = slots_[static_cast<int>(s)];
        if (slot.intervalUs == 0) return false;
        if (slot.restart) {
            slot.restart = false;
            slot.nextUs = nowUs;
        }
        // Half a loop period of slack so a 100 Hz stream on a 100 Hz loop fires every cycle.
        if (nowUs + kSlackUs < slot.nextUs) return false;
        slot.nextUs += slot.intervalUs;
        if (slot.nextUs + slot.intervalUs < nowUs) slot.nextUs = nowUs + slot.intervalUs;
        return true;
    }

    static constexpr uint64_t kSlackUs = 5000;

  private:
    struct Slot {
        uint32_t intervalUs{0};
        uint64_t nextUs{0};
        bool restart{true};
    };
    Slot slots_[kStreamCount]{};
};

}  // namespace imu::fw::app
