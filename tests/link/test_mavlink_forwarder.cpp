// The forwarder on its own: what a forward target may be, frames out one per datagram and
// unchanged, a peer's datagram back to the IMU, and a peer with nothing listening reported as such.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "../support/loopback_socket.hpp"
#include "link/mavlink_forwarder.hpp"
#include "protocol/encoder.hpp"
#include "protocol/msg_system.hpp"

using namespace imu;

namespace {

struct UdpSocket {
    int port{0};  // before fd: the constructor sets it while binding fd
    int fd{-1};
    UdpSocket() : fd(test::bindLoopback(SOCK_DGRAM, port)) {}
    ~UdpSocket() { ::close(fd); }
    // One datagram within `ms`, with the sender's address; empty when none came.
    std::vector<std::uint8_t> receive(int ms, sockaddr_in* from = nullptr) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, ms) <= 0) return {};
        std::array<std::uint8_t, 2048> buf{};
        sockaddr_in sender{};
        socklen_t len = sizeof sender;
        const ssize_t n =
            ::recvfrom(fd, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&sender), &len);
        if (from) *from = sender;
        return n > 0 ? std::vector<std::uint8_t>(buf.begin(), buf.begin() + n)
                     : std::vector<std::uint8_t>{};
    }
};

std::vector<std::uint8_t> heartbeatFrame(mavlink::Encoder& encoder) {
    std::array<std::uint8_t, mavlink::kMaxFrameLength> frame{};
    const std::size_t n = encoder.encode(mavlink::msg::Heartbeat{}, frame);
    return {frame.begin(), frame.begin() + n};
}

// A UDP port on loopback that nothing listens on (bound, then closed).
int closedPort() {
    UdpSocket s;
    return s.port;
}

}  // namespace

TEST(ForwardTarget, AcceptsUdpHostPortOnly) {
    std::string error;
    const auto t = link::parseForwardTarget("udp:127.0.0.1:14550", error);
    ASSERT_TRUE(t) << error;
    EXPECT_EQ(t->host, "127.0.0.1");
    EXPECT_EQ(t->port, 14550);
    EXPECT_EQ(link::toString(*t), "udp:127.0.0.1:14550");
    EXPECT_FALSE(link::parseForwardTarget("tcp:127.0.0.1:5760", error));
    EXPECT_NE(error.find("udp:HOST:PORT"), std::string::npos) << error;
    EXPECT_FALSE(link::parseForwardTarget("udp:127.0.0.1", error));
    EXPECT_FALSE(link::parseForwardTarget("", error));
}

TEST(MavlinkForwarder, FramesGoOutOnePerDatagramAndRepliesComeBack) {
    UdpSocket peer;
    link::MavlinkForwarder forwarder({{"127.0.0.1", peer.port}});
    std::mutex mutex;
    std::vector<std::vector<std::uint8_t>> toVehicle;
    std::string error;
    ASSERT_TRUE(forwarder.start(
        [&](std::span<const std::uint8_t> bytes) {
            std::lock_guard lock(mutex);
            toVehicle.emplace_back(bytes.begin(), bytes.end());
        },
        error))
        << error;

    mavlink::Encoder encoder(1, 1);
    const auto a = heartbeatFrame(encoder), b = heartbeatFrame(encoder);
    std::vector<std::uint8_t> stream = {0x00, 0x55};  // garbage before the frames is not sent
    stream.insert(stream.end(), a.begin(), a.end());
    stream.insert(stream.end(), b.begin(), b.begin() + 5);  // b split across two reads
    forwarder.fromVehicle(stream);
    forwarder.fromVehicle(std::span(b).subspan(5));

    sockaddr_in from{};
    EXPECT_EQ(peer.receive(1000, &from), a);
    EXPECT_EQ(peer.receive(1000), b);
    EXPECT_TRUE(peer.receive(100).empty());

    const std::vector<std::uint8_t> reply = {0xfd, 0x01, 0x02};
    ::sendto(peer.fd, reply.data(), reply.size(), 0, reinterpret_cast<sockaddr*>(&from),
             sizeof from);
    for (int i = 0; i < 100; ++i) {
        {
            std::lock_guard lock(mutex);
            if (!toVehicle.empty()) break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    forwarder.stop();
    ASSERT_EQ(toVehicle.size(), 1u);
    EXPECT_EQ(toVehicle[0], reply);
    const auto c = forwarder.counters();
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].framesOut, 2u);
    EXPECT_EQ(c[0].bytesOut, a.size() + b.size());
    EXPECT_EQ(c[0].datagramsIn, 1u);
    EXPECT_EQ(c[0].refusals, 0u);
    EXPECT_EQ(link::describe(c[0]).find("not listening"), std::string::npos);
}

TEST(MavlinkForwarder, PeerWithNothingListeningIsReportedNotListening) {
    const int port = closedPort();
    link::MavlinkForwarder forwarder({{"127.0.0.1", port}});
    std::string error;
    ASSERT_TRUE(forwarder.start([](std::span<const std::uint8_t>) {}, error)) << error;
    mavlink::Encoder encoder(1, 1);
    for (int i = 0; i < 20; ++i) {
        forwarder.fromVehicle(heartbeatFrame(encoder));
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        if (forwarder.counters()[0].refusals > 0) break;
    }
    forwarder.stop();
    const auto c = forwarder.counters()[0];
    EXPECT_GT(c.refusals, 0u) << link::describe(c);
    EXPECT_NE(link::describe(c).find("not listening"), std::string::npos) << link::describe(c);
}

TEST(MavlinkForwarder, UnresolvableHostFailsToStartWithTheReason) {
    link::MavlinkForwarder forwarder({{"no-such-host.invalid", 14550}});
    std::string error;
    EXPECT_FALSE(forwarder.start([](std::span<const std::uint8_t>) {}, error));
    EXPECT_NE(error.find("cannot resolve host 'no-such-host.invalid'"), std::string::npos) << error;
}
