#pragma once
// Shared helpers of the link tests: MAVLink golden frames, noise, a scripted fake transport and
// an openpty() pair.
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "link/frame_validator.hpp"
#include "link/link.hpp"

namespace imu::link::test {

inline std::vector<std::uint8_t> fromHex(const std::string& hex) {
    std::vector<std::uint8_t> out;
    for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
        out.push_back(static_cast<std::uint8_t>(std::stoi(hex.substr(i, 2), nullptr, 16)));
    }
    return out;
}

// Golden MAVLink v2 frames (sysid 1, compid 1) from the project's protocol notes.
inline const std::vector<std::uint8_t> kHeartbeat =
    fromHex("fd09000000010100000000000000120800040316d2");
inline const std::vector<std::uint8_t> kAttitude =
    fromHex("fd1000000101011e0000e8030000cdcccc3dcdcc4cbe0000c03fa83d");

inline std::vector<std::uint8_t> goodStream(int copies) {
    std::vector<std::uint8_t> out;
    for (int i = 0; i < copies; ++i) {
        out.insert(out.end(), kHeartbeat.begin(), kHeartbeat.end());
        out.insert(out.end(), kAttitude.begin(), kAttitude.end());
    }
    return out;
}

// Deterministic noise with no 0xFD start byte, so no frame can ever be found in it.
inline std::vector<std::uint8_t> noise(std::size_t n, std::uint32_t seed = 1) {
    std::vector<std::uint8_t> out(n);
    for (auto& b : out) {
        seed = seed * 1664525u + 1013904223u;
        b = static_cast<std::uint8_t>(seed >> 24);
        if (b == 0xFD) b = 0x5A;
    }
    return out;
}

// A transport whose input is produced by `source(baud)` on each read; writes are recorded.
class FakeLink final : public Link {
  public:
    using Source = std::function<std::vector<std::uint8_t>(int baud)>;
    explicit FakeLink(Source source, bool acceptsWrites = true)
        : source_(std::move(source)), acceptsWrites_(acceptsWrites) {}

    bool open() override {
        setState(LinkState::Open);
        ++opens;
        return true;
    }
    void close() override { setState(LinkState::Closed); }
    std::ptrdiff_t read(std::span<std::uint8_t> buffer,
                        std::chrono::milliseconds timeout) override {
        std::vector<std::uint8_t> next = source_(baud_);
        if (next.empty()) {
            std::this_thread::sleep_for(timeout);
            return 0;
        }
        const std::size_t n = std::min(next.size(), buffer.size());
        std::copy_n(next.begin(), n, buffer.begin());
        countIn(n);
        // Pace the fake roughly like a serial line so probes see several reads per rate.
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        return static_cast<std::ptrdiff_t>(n);
    }
    std::ptrdiff_t write(std::span<const std::uint8_t> data, std::chrono::milliseconds) override {
        if (!acceptsWrites_) return 0;
        std::lock_guard lock(mutex_);
        written.insert(written.end(), data.begin(), data.end());
        countOut(data.size());
        return static_cast<std::ptrdiff_t>(data.size());
    }
    bool setBaud(int baud) override {
        baud_ = baud;
        baudsTried.push_back(baud);
        return true;
    }
    int baud() const override { return baud_; }
    bool supportsBaud() const override { return true; }
    std::string describe() const override { return "fake"; }

    std::vector<std::uint8_t> writtenCopy() {
        std::lock_guard lock(mutex_);
        return written;
    }

    std::vector<int> baudsTried;
    int opens{0};

  private:
    Source source_;
    bool acceptsWrites_;
    int baud_{115200};
    std::mutex mutex_;
    std::vector<std::uint8_t> written;
};

// An openpty() pair; the slave side stays open only while `keepSlave` (so a test's link holds
// the only other reference when it wants hang-up semantics).
struct PtyPair {
    int master{-1};
    int slave{-1};
    std::string slavePath;

    PtyPair() {
        char name[256] = {};
        if (::openpty(&master, &slave, name, nullptr, nullptr) == 0) slavePath = name;
    }
    ~PtyPair() {
        closeMaster();
        closeSlave();
    }
    void closeMaster() {
        if (master >= 0) ::close(master);
        master = -1;
    }
    void closeSlave() {
        if (slave >= 0) ::close(slave);
        slave = -1;
    }
    // The baud rate the slave side is configured for, as seen from the master.
    speed_t slaveSpeed() const {
        termios tio{};
        ::tcgetattr(master, &tio);
        return ::cfgetospeed(&tio);
    }
};

}  // namespace imu::link::test
