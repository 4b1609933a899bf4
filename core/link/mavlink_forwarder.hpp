#pragma once
// Shares the IMU's link with other MAVLink tools (QGroundControl, MAVProxy, PlotJuggler), as
// MAVProxy's --out does: every frame received from the IMU goes out unchanged, one datagram per
// frame, to each UDP peer ("udp:HOST:PORT"); the datagrams a peer sends back go to the IMU, so
// the other tool can read and set parameters. The peers' replies are accepted from the address
// each one is sent to (the socket is connected to it).
//
// Forwarding never blocks nor slows the main link: frames are sent with MSG_DONTWAIT from the
// link thread; one the socket buffer cannot take (or that a peer not listening refuses) is
// dropped and counted. A thread of its own receives from the peers.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "protocol/parser.hpp"

namespace imu::link {

struct ForwardTarget {
    std::string host;
    int port{0};
    bool operator==(const ForwardTarget&) const = default;
};

// "udp:HOST:PORT" (HOST a name, an IPv4 address or [IPv6]); empty and `error` set otherwise.
std::optional<ForwardTarget> parseForwardTarget(std::string_view text, std::string& error);
std::string toString(const ForwardTarget& target);

struct ForwardPeerCounters {
    std::string target;          // "udp:127.0.0.1:14550"
    std::uint64_t framesOut{0};  // frames from the IMU sent to the peer
    std::uint64_t bytesOut{0};
    std::uint64_t framesDropped{0};  // socket buffer full, or the peer refused (not listening)
    std::uint64_t datagramsIn{0};    // datagrams from the peer, handed to the IMU
    std::uint64_t bytesIn{0};
    // ICMP "port unreachable" reports: nothing listens on the peer's port. UDP cannot tell a
    // frame that reached a listener from one that did not, so framesOut counts what was sent.
    std::uint64_t refusals{0};
};

// "udp:127.0.0.1:14550: 120 frames (4,100 bytes) out, 0 dropped, 2 datagrams (40 bytes) in"
// plus ", not listening (3 refusals)" when the peer refused.
std::string describe(const ForwardPeerCounters& counters);

class MavlinkForwarder {
  public:
    // Bytes a peer sent (one datagram), to go to the IMU; called on the forwarder's thread.
    using ToVehicle = std::function<void(std::span<const std::uint8_t>)>;

    explicit MavlinkForwarder(std::vector<ForwardTarget> targets);
    ~MavlinkForwarder();
    MavlinkForwarder(const MavlinkForwarder&) = delete;
    MavlinkForwarder& operator=(const MavlinkForwarder&) = delete;

    // Resolves the peers and opens one socket each; false with `error` when one cannot be.
    bool start(ToVehicle toVehicle, std::string& error);
    void stop();

    // Link thread: bytes from the IMU; every complete frame goes to every peer.
    void fromVehicle(std::span<const std::uint8_t> bytes);
    // A new connection: a half frame of the old one is forgotten (link thread).
    void resetParser() { parser_ = mavlink::Parser(); }

    std::vector<ForwardPeerCounters> counters() const;

  private:
    struct Peer;
    void receiveLoop();

    std::vector<ForwardTarget> targets_;
    std::vector<std::unique_ptr<Peer>> peers_;
    ToVehicle toVehicle_;
    mavlink::Parser parser_;
    int wakeRead_{-1}, wakeWrite_{-1};
    std::thread thread_;
    std::atomic<bool> running_{false};
};

}  // namespace imu::link
