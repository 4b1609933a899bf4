#pragma once
// What the firmware's services count (for tools, tests and the benchmark).
#include <cstdint>

namespace imu::fw::app {

struct AppCounters {
    uint32_t cycles{0};
    // 100 Hz cycles that never ran: the loop came back more than one period late and started
    // again from then (reported as NAMED_VALUE_INT CYC_SKIP).
    uint32_t cyclesSkipped{0};
    uint32_t paramSets{0};
    uint32_t paramRejected{0};
    uint32_t unknownParams{0};
    uint32_t commands{0};
    uint32_t gpsMessages{0};
    uint32_t com2Bytes{0};
    uint32_t com1Bytes{0};
};

}  // namespace imu::fw::app
