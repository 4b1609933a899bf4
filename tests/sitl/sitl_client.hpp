#pragma once
// Test helpers: an imu-sitl child process and a MAVLink client on a TCP socket or a pty.
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "../support/sitl_child.hpp"
#include "protocol/mavlink.hpp"
#include "protocol/msg_attitude.hpp"
#include "protocol/msg_command.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/msg_sensor.hpp"
#include "protocol/msg_system.hpp"

namespace imu::test {

// imu-sitl (IMU_SITL_PATH: in test_mcu_qemu the QEMU launcher) with `args`.
class SitlProcess : public SitlChild {
  public:
    explicit SitlProcess(const std::vector<std::string>& args) : SitlChild(IMU_SITL_PATH, args) {}
};

class MavClient {
  public:
    static MavClient tcp(int port);
    static MavClient pty(const std::string& path);
    MavClient(MavClient&& other) noexcept;
    ~MavClient();

    bool ok() const { return fd_ >= 0; }
    void close();

    template <typename M>
    bool send(const M& msg) {
        std::uint8_t buf[mavlink::kMaxFrameLength];
        const std::size_t n = encoder_.encode(msg, buf);
        return writeAll(buf, n);
    }

    // Reads frames for up to `timeout`; stops early when onFrame returns true.
    bool readUntil(std::chrono::milliseconds timeout,
                   const std::function<bool(const mavlink::Frame&)>& onFrame);

    template <typename M>
    bool waitFor(std::chrono::milliseconds timeout, const std::function<bool(const M&)>& match,
                 M* out = nullptr) {
        return readUntil(timeout, [&](const mavlink::Frame& f) {
            if (auto m = f.as<M>()) {
                if (match(*m)) {
                    if (out) *out = *m;
                    return true;
                }
            }
            return false;
        });
    }

    const mavlink::ParserStats& stats() const { return parser_.stats(); }

  private:
    explicit MavClient(int fd) : fd_(fd) {}
    bool writeAll(const std::uint8_t* data, std::size_t n);

    int fd_ = -1;
    mavlink::Parser parser_;
    mavlink::Encoder encoder_{255, 190};
};

mavlink::msg::ParamSet paramSet(const char* id, float value);
mavlink::msg::ParamRequestRead paramRead(const char* id, int index = -1);
mavlink::msg::CommandLong command(std::uint16_t cmd, float p1 = 0, float p2 = 0);
std::string tempPath(const std::string& stem);

}  // namespace imu::test
