#pragma once
// Automatic baud rate detection: try each rate for a bounded time and lock on the first one at
// which valid frames (good checksums) arrive. Worst case: rates x timePerRate (5 x 400 ms = 2 s).
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "link/frame_validator.hpp"
#include "link/link.hpp"

namespace imu::link {

struct BaudProbeOptions {
    std::vector<int> rates{921600, 460800, 230400, 115200, 57600};
    std::chrono::milliseconds timePerRate{400};
    std::size_t framesToLock{2};
};

struct BaudTrial {
    int baud{0};
    std::size_t bytes{0};
    std::size_t goodFrames{0};
    std::chrono::milliseconds elapsed{0};
};

struct BaudProbeResult {
    int baud{0};                      // 0: no rate locked
    std::vector<std::uint8_t> bytes;  // what arrived at the locked rate, for the parser
    std::vector<BaudTrial> trials;
    std::string error;
    bool locked() const { return baud != 0; }
};

// `link` must be open and support setBaud(). `preferred` (e.g. the last locked rate) is tried
// first when non-zero. `cancelled` is polled between reads. On success the link stays at the
// locked rate; on failure it is left at the last rate tried (and may be Lost, see link.state()).
BaudProbeResult probeBaud(Link& link, FrameValidator& validator,
                          const BaudProbeOptions& options = {}, int preferred = 0,
                          const std::function<bool()>& cancelled = {});

}  // namespace imu::link
