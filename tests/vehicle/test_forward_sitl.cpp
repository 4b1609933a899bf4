// MAVLink forwarding end to end against the real firmware (imu-sitl): a second MAVLink client on
// the forward port sees every frame the ground station received (count and bytes equal, one
// frame per datagram, unchanged), and its PARAM_SET goes through the ground station to imu-sitl,
// whose PARAM_VALUE echo comes back to the client with the new value.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "../support/sitl_child.hpp"
#include "protocol/encoder.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/parser.hpp"
#include "protocol/text.hpp"
#include "vehicle/clock.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"

using namespace imu;

namespace {

template <typename Pred>
bool waitUntil(Pred pred, double seconds) {
    const double deadline = vehicle::monotonicSeconds() + seconds;
    while (vehicle::monotonicSeconds() < deadline) {
        if (pred()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return pred();
}

// The other tool (QGroundControl, MAVProxy): a UDP socket on the forward port that counts what
// it receives and can answer the ground station's forward socket.
class ForwardClient {
  public:
    ForwardClient() {
        fd_ = test::bindLoopback(SOCK_DGRAM, port_, 8 << 20);
        thread_ = std::thread([this] { run(); });
    }
    ~ForwardClient() {
        stop_ = true;
        thread_.join();
        ::close(fd_);
    }
    int port() const { return port_; }
    std::uint64_t datagrams() const { return datagrams_; }
    std::uint64_t bytes() const { return bytes_; }
    std::uint64_t notOneFrame() const { return notOneFrame_; }
    float lastMagDec() const { return magDec_; }
    std::uint8_t vehicleSystem() const { return sysid_; }

    bool sendToGroundStation(std::span<const std::uint8_t> frame) {
        std::lock_guard lock(mutex_);
        if (peerLength_ == 0) return false;
        return ::sendto(fd_, frame.data(), frame.size(), 0,
                        reinterpret_cast<const sockaddr*>(&peer_),
                        peerLength_) == static_cast<ssize_t>(frame.size());
    }

  private:
    void run() {
        std::uint8_t buffer[2048];
        while (!stop_) {
            pollfd p{fd_, POLLIN, 0};
            if (::poll(&p, 1, 20) <= 0) continue;
            sockaddr_storage from{};
            socklen_t length = sizeof from;
            const ssize_t n = ::recvfrom(fd_, buffer, sizeof buffer, 0,
                                         reinterpret_cast<sockaddr*>(&from), &length);
            if (n <= 0) continue;
            {
                std::lock_guard lock(mutex_);
                peer_ = from;
                peerLength_ = length;
            }
            ++datagrams_;
            bytes_ += static_cast<std::uint64_t>(n);
            // Exactly one whole frame per datagram, as it left the firmware.
            mavlink::Parser parser;
            int frames = 0;
            std::size_t frameBytes = 0;
            parser.feed(std::span<const std::uint8_t>(buffer, static_cast<std::size_t>(n)),
                        [&](const mavlink::Frame& f) {
                            ++frames;
                            frameBytes = f.rawLength;
                            if (f.msgid == 0) sysid_ = f.sysid;
                            if (auto v = f.as<mavlink::msg::ParamValue>();
                                v && mavlink::textOf(v->paramId) == "MAG_DEC")
                                magDec_ = v->paramValue;
                        });
            if (frames != 1 || frameBytes != static_cast<std::size_t>(n)) ++notOneFrame_;
        }
    }

    int fd_ = -1;
    int port_ = 0;
    std::atomic<bool> stop_{false};
    std::atomic<std::uint64_t> datagrams_{0}, bytes_{0}, notOneFrame_{0};
    std::atomic<float> magDec_{NAN};
    std::atomic<std::uint8_t> sysid_{0};
    std::mutex mutex_;
    sockaddr_storage peer_{};
    socklen_t peerLength_ = 0;
    std::thread thread_;
};

}  // namespace

TEST(ForwardSitl, SecondClientSeesEveryFrameAndItsParamSetReachesTheFirmware) {
    test::SitlChild sitl(IMU_SITL_PATH, {"--tcp", "auto", "--no-pty", "--motion", "static"});
    ASSERT_TRUE(sitl.ready()) << sitl.output();
    ForwardClient client;

    vehicle::Vehicle v;
    vehicle::MavlinkSourceOptions options;
    options.forwards = {{"127.0.0.1", client.port()}};
    std::string error;
    auto source = vehicle::MavlinkTelemetrySource::fromSpec(
        "tcp:127.0.0.1:" + std::to_string(sitl.tcpPort()), v, error, options);
    ASSERT_TRUE(source) << error;
    ASSERT_TRUE(source->start(error)) << error;
    ASSERT_TRUE(waitUntil([&] { return v.state().snapshot().attitudeUpdates > 100; }, 15))
        << source->lastError();
    ASSERT_TRUE(waitUntil([&] { return client.vehicleSystem() != 0; }, 5));

    // The other tool sets a parameter; the firmware's echo reaches it through the ground station.
    mavlink::Encoder encoder(250, 190);
    mavlink::msg::ParamSet set;
    set.targetSystem = client.vehicleSystem();
    set.targetComponent = 1;
    set.paramId = mavlink::makeText<16>("MAG_DEC");
    set.paramValue = 4.25f;
    set.paramType = 9;  // MAV_PARAM_TYPE_REAL32
    std::uint8_t frame[mavlink::kMaxFrameLength];
    const std::size_t n = encoder.encode(set, frame);
    ASSERT_TRUE(client.sendToGroundStation({frame, n}));
    ASSERT_TRUE(waitUntil([&] { return client.lastMagDec() == 4.25f; }, 5))
        << "no PARAM_VALUE echo with the new value; last " << client.lastMagDec();
    // The ground station saw the echo too (its own parameter table follows).
    EXPECT_TRUE(waitUntil(
        [&] {
            const auto p = v.state().snapshot().parameters;
            const auto it = p.find("MAG_DEC");
            return it != p.end() && it->second.value == 4.25f;
        },
        2));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));

    source->stop();
    const auto parsed = source->parserStats();
    const auto forwarded = source->forwardCounters();
    ASSERT_EQ(forwarded.size(), 1u);
    ASSERT_TRUE(waitUntil([&] { return client.datagrams() >= forwarded[0].framesOut; }, 2));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::uint64_t framesIn = std::uint64_t(parsed.framesOk) + parsed.unknownMessages;
    std::printf(
        "main link: %llu bytes, %llu frames (%llu bytes in frames); forwarded %llu frames "
        "(%llu bytes), %llu dropped; client received %llu datagrams (%llu bytes), "
        "%llu datagrams from the client\n",
        (unsigned long long)source->linkStats().bytesIn, (unsigned long long)framesIn,
        (unsigned long long)parsed.bytesInFrames, (unsigned long long)forwarded[0].framesOut,
        (unsigned long long)forwarded[0].bytesOut, (unsigned long long)forwarded[0].framesDropped,
        (unsigned long long)client.datagrams(), (unsigned long long)client.bytes(),
        (unsigned long long)forwarded[0].datagramsIn);
    EXPECT_EQ(forwarded[0].framesDropped, 0u);
    EXPECT_EQ(client.notOneFrame(), 0u);
    EXPECT_EQ(client.datagrams(), framesIn);
    EXPECT_EQ(client.bytes(), parsed.bytesInFrames);
    EXPECT_EQ(forwarded[0].framesOut, framesIn);
    EXPECT_EQ(parsed.bytesDiscarded, 0u) << "imu-sitl's stream has no garbage";
    EXPECT_EQ(forwarded[0].datagramsIn, 1u);
}
