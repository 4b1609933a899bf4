#pragma once
// A small MAVLink vehicle on a TCP port for the source tests: streams HEARTBEAT (1 Hz) and
// ATTITUDE_QUATERNION (100 Hz), serves a parameter table (dropping some PARAM_VALUE of each
// PARAM_REQUEST_LIST to exercise the re-requests) and echoes PARAM_SET. One client at a time.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "protocol/mavlink.hpp"

namespace imu::test {

class FakeVehicleServer {
  public:
    // port 0: any free port (see port()).
    explicit FakeVehicleServer(int port = 0, int dropEvery = 3) : dropEvery_(dropEvery) {
        for (int i = 0; i < 12; ++i) params_.push_back({"P" + std::to_string(i), float(i) * 0.5f});
        listen_ = ::socket(AF_INET, SOCK_STREAM, 0);
        int one = 1;
        ::setsockopt(listen_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = htons(static_cast<uint16_t>(port));
        if (::bind(listen_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
            ::listen(listen_, 4) != 0) {
            ::close(listen_);
            listen_ = -1;
            return;
        }
        socklen_t len = sizeof a;
        ::getsockname(listen_, reinterpret_cast<sockaddr*>(&a), &len);
        port_ = ntohs(a.sin_port);
        thread_ = std::thread([this] { run(); });
    }
    ~FakeVehicleServer() { stop(); }

    bool ok() const { return listen_ >= 0; }
    int port() const { return port_; }
    unsigned long listRequests() const { return listRequests_; }
    unsigned long readRequests() const { return readRequests_; }
    unsigned long accepted() const { return accepted_; }
    std::size_t paramCount() const { return params_.size(); }
    // Off: the vehicle goes silent (no HEARTBEAT, no attitude), the connection stays up.
    void setStreaming(bool on) { streaming_ = on; }

    // Closes the client and the listening socket, like a killed process.
    void stop() {
        stop_ = true;
        if (thread_.joinable()) thread_.join();
        if (client_ >= 0) ::close(client_);
        if (listen_ >= 0) ::close(listen_);
        client_ = listen_ = -1;
    }

  private:
    struct Param {
        std::string name;
        float value;
    };

    template <typename M>
    void send(const M& m) {
        if (client_ < 0) return;
        std::array<uint8_t, mavlink::kMaxFrameLength> buf{};
        const std::size_t n = encoder_.encode(m, buf);
        if (::send(client_, buf.data(), n, MSG_NOSIGNAL) < 0) {
            ::close(client_);
            client_ = -1;
        }
    }

    void sendParam(std::size_t i) {
        mavlink::msg::ParamValue p;
        p.paramId = mavlink::makeText<16>(params_[i].name);
        p.paramValue = params_[i].value;
        p.paramCount = static_cast<uint16_t>(params_.size());
        p.paramIndex = static_cast<uint16_t>(i);
        p.paramType = 9;
        send(p);
    }

    void onFrame(const mavlink::Frame& f) {
        using namespace mavlink::msg;
        if (f.as<ParamRequestList>()) {
            ++listRequests_;
            for (std::size_t i = 0; i < params_.size(); ++i)
                if (dropEvery_ <= 0 || i % std::size_t(dropEvery_) != 1) sendParam(i);
        } else if (auto r = f.as<ParamRequestRead>()) {
            ++readRequests_;
            if (r->paramIndex >= 0 && std::size_t(r->paramIndex) < params_.size())
                sendParam(std::size_t(r->paramIndex));
        } else if (auto s = f.as<ParamSet>()) {
            for (std::size_t i = 0; i < params_.size(); ++i)
                if (params_[i].name == mavlink::textOf(s->paramId)) {
                    params_[i].value = s->paramValue;
                    sendParam(i);
                }
        }
    }

    void run() {
        using Clock = std::chrono::steady_clock;
        const auto start = Clock::now();
        auto nextAttitude = start, nextHeartbeat = start;
        uint8_t buf[1024];
        while (!stop_) {
            pollfd fds[2];
            nfds_t n = 0;
            fds[n++] = {listen_, POLLIN, 0};
            if (client_ >= 0) fds[n++] = {client_, POLLIN, 0};
            ::poll(fds, n, 2);
            if (fds[0].revents & POLLIN) {
                const int c = ::accept(listen_, nullptr, nullptr);
                if (c >= 0) {
                    if (client_ >= 0) ::close(client_);
                    client_ = c;
                    ++accepted_;
                    parser_ = mavlink::Parser();
                }
            }
            if (client_ >= 0 && n == 2 && (fds[1].revents & (POLLIN | POLLHUP))) {
                const ssize_t got = ::recv(client_, buf, sizeof buf, 0);
                if (got <= 0) {
                    ::close(client_);
                    client_ = -1;
                } else {
                    parser_.feed(std::span<const uint8_t>(buf, std::size_t(got)),
                                 [&](const mavlink::Frame& f) { onFrame(f); });
                }
            }
            const auto now = Clock::now();
            const double t = std::chrono::duration<double>(now - start).count();
            if (!streaming_) {
                nextHeartbeat = nextAttitude = now;
                continue;
            }
            if (now >= nextHeartbeat) {
                nextHeartbeat += std::chrono::seconds(1);
                mavlink::msg::Heartbeat hb;
                hb.type = 2;
                hb.systemStatus = 4;
                send(hb);
            }
            if (now >= nextAttitude) {
                nextAttitude += std::chrono::milliseconds(10);
                mavlink::msg::AttitudeQuaternion q;
                q.timeBootMs = static_cast<uint32_t>(t * 1000);
                q.q1 = float(std::cos(0.25 * t));
                q.q4 = float(std::sin(0.25 * t));  // yaw 0.5 rad/s
                q.yawspeed = 0.5f;
                send(q);
            }
        }
    }

    int dropEvery_;
    std::vector<Param> params_;
    int listen_ = -1;
    int client_ = -1;
    int port_ = 0;
    std::thread thread_;
    std::atomic<bool> stop_{false};
    std::atomic<bool> streaming_{true};
    std::atomic<unsigned long> listRequests_{0}, readRequests_{0}, accepted_{0};
    mavlink::Encoder encoder_{1, 1};
    mavlink::Parser parser_;
};

}  // namespace imu::test
