#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <thread>

#include "link/link_runner.hpp"
#include "link/tcp_link.hpp"

using namespace imu::link;
using namespace std::chrono_literals;

namespace {

// A one-client TCP server on 127.0.0.1 that can go away and come back on the same port.
class TestServer {
  public:
    explicit TestServer(int port = 0) { listenOn(port); }
    ~TestServer() { shutdown(); }

    void listenOn(int port) {
        listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
        const int one = 1;
        ::setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        address.sin_port = htons(static_cast<std::uint16_t>(port));
        if (::bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
            ::listen(listener_, 4) != 0) {
            ADD_FAILURE() << "cannot listen on port " << port;
        }
        socklen_t length = sizeof address;
        ::getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length);
        port_ = ntohs(address.sin_port);
    }
    int port() const { return port_; }

    bool accept(std::chrono::milliseconds timeout) {
        pollfd pfd{listener_, POLLIN, 0};
        if (::poll(&pfd, 1, int(timeout.count())) <= 0) return false;
        client_ = ::accept(listener_, nullptr, nullptr);
        return client_ >= 0;
    }
    void send(const std::string& text) { ::send(client_, text.data(), text.size(), MSG_NOSIGNAL); }
    std::string receive(std::size_t want, std::chrono::milliseconds timeout) {
        std::string got;
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (got.size() < want && std::chrono::steady_clock::now() < deadline) {
            pollfd pfd{client_, POLLIN, 0};
            if (::poll(&pfd, 1, 20) <= 0) continue;
            char buffer[256];
            const ssize_t n = ::recv(client_, buffer, sizeof buffer, 0);
            if (n <= 0) break;
            got.append(buffer, std::size_t(n));
        }
        return got;
    }
    void shutdown() {
        if (client_ >= 0) ::close(client_);
        if (listener_ >= 0) ::close(listener_);
        client_ = listener_ = -1;
    }

  private:
    int listener_{-1};
    int client_{-1};
    int port_{0};
};

std::string drain(LinkRunner& runner, std::size_t want) {
    std::vector<std::uint8_t> got;
    for (int i = 0; i < 200 && got.size() < want; ++i) {
        runner.receive(got);
        std::this_thread::sleep_for(5ms);
    }
    return {got.begin(), got.end()};
}

std::vector<std::uint8_t> bytes(const std::string& text) {
    return {text.begin(), text.end()};
}

}  // namespace

TEST(TcpLink, ConnectsAndCarriesDataBothWays) {
    TestServer server;
    TcpLink link("127.0.0.1", server.port());
    ASSERT_TRUE(link.open()) << link.lastError();
    ASSERT_TRUE(server.accept(1s));
    server.send("downlink");
    std::array<std::uint8_t, 64> buffer{};
    std::string got;
    for (int i = 0; i < 50 && got.size() < 8; ++i) {
        const auto n = link.read(buffer, 20ms);
        ASSERT_GE(n, 0) << link.lastError();
        got.append(buffer.begin(), buffer.begin() + n);
    }
    EXPECT_EQ(got, "downlink");
    const auto up = bytes("uplink");
    EXPECT_EQ(link.write(up, 100ms), 6);
    EXPECT_EQ(server.receive(6, 1s), "uplink");
}

TEST(TcpLink, RefusedConnectFailsWithClearError) {
    int port = 0;
    {
        TestServer probe;  // find a free port, then free it
        port = probe.port();
    }
    TcpLink link("127.0.0.1", port);
    EXPECT_FALSE(link.open());
    EXPECT_EQ(link.state(), LinkState::Closed);
    EXPECT_NE(link.lastError().find("refused"), std::string::npos) << link.lastError();
    EXPECT_EQ(link.failure(), LinkFailure::Refused);

    TcpLink unknown("no-such-host.invalid", 5760);
    EXPECT_FALSE(unknown.open());
    EXPECT_EQ(unknown.failure(), LinkFailure::UnknownHost);
    EXPECT_NE(unknown.lastError().find("no-such-host.invalid"), std::string::npos)
        << unknown.lastError();
}

TEST(TcpLink, RunnerReconnectsAfterTheServerComesBack) {
    auto server = std::make_unique<TestServer>();
    const int port = server->port();
    LinkRunner runner(std::make_unique<TcpLink>("127.0.0.1", port));
    runner.start();
    ASSERT_TRUE(runner.waitForState(LinkState::Open, 2s)) << runner.lastError();
    ASSERT_TRUE(server->accept(1s));
    server->send("one");
    EXPECT_EQ(drain(runner, 3), "one");
    ASSERT_TRUE(runner.send(bytes("ping")));
    EXPECT_EQ(server->receive(4, 1s), "ping");

    server->shutdown();  // remote close
    ASSERT_TRUE(runner.waitForState(LinkState::Lost, 2s));
    EXPECT_FALSE(runner.lastError().empty());
    std::this_thread::sleep_for(300ms);  // a few refused reconnects while the server is down

    server = std::make_unique<TestServer>(port);
    const auto back = std::chrono::steady_clock::now();
    ASSERT_TRUE(runner.waitForState(LinkState::Open, 3s)) << runner.lastError();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - back).count();
    std::printf("tcp reconnect after the server came back: %.3f s\n", seconds);
    ASSERT_TRUE(server->accept(1s));
    server->send("two");
    EXPECT_EQ(drain(runner, 3), "two");
    const auto counters = runner.counters();
    EXPECT_EQ(counters.connects, 2u);
    EXPECT_EQ(counters.losses, 1u);
    runner.stop();
    EXPECT_EQ(runner.state(), LinkState::Closed);
}
