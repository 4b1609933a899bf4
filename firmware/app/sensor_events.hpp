#pragma once
// The drivers' events as STATUSTEXT: each new message once, with the severity the driver gave it
// (INFO for a chip found or recovered, WARNING for a fault); while a sensor is not healthy its
// message again every 5 s as a WARNING, so a ground station that connects later still learns it.
#include <cstdint>

#include "app/sensor_frontend.hpp"
#include "app/status_text.hpp"
#include "drivers/sensor_health.hpp"
#include "protocol/enums.hpp"

namespace imu::fw::app {

class SensorEvents {
  public:
    static constexpr uint64_t kFaultRepeatUs = 5000000;

    // `repeatFaults`: false before boot is done (the boot report sends each message once).
    void report(const SensorFrontend& sensors, MavlinkTx& tx, uint64_t nowUs, bool repeatFaults) {
        const drivers::SensorHealth* health[kSensors] = {
            &sensors.gyroHealth(), &sensors.accelHealth(), &sensors.magHealth()};
        for (int i = 0; i < kSensors; ++i) {
            const drivers::SensorHealth& h = *health[i];
            const bool fresh = h.messageSequence != reportedSequence_[i];
            const bool repeat = !h.healthy && repeatFaults && h.messageSequence != 0 &&
                                nowUs - lastReportUs_[i] >= kFaultRepeatUs;
            if (!fresh && !repeat) continue;
            reportedSequence_[i] = h.messageSequence;
            lastReportUs_[i] = nowUs;
            if (h.messageSequence == 0) continue;
            const uint8_t severity =
                fresh ? h.messageSeverity : static_cast<uint8_t>(mavlink::MAV_SEVERITY_WARNING);
            sendStatusText(tx, severity, h.message.c_str());
        }
    }

  private:
    static constexpr int kSensors = 3;
    uint32_t reportedSequence_[kSensors]{};
    uint64_t lastReportUs_[kSensors]{};
};

}  // namespace imu::fw::app
