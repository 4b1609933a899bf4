#include <gtest/gtest.h>

#include <thread>

#include "link/udp_link.hpp"

using namespace imu::link;
using namespace std::chrono_literals;

namespace {

std::string readText(Link& link, std::size_t want) {
    std::array<std::uint8_t, 512> buffer{};
    std::string got;
    for (int i = 0; i < 50 && got.size() < want; ++i) {
        const auto n = link.read(buffer, 20ms);
        if (n > 0) got.append(buffer.begin(), buffer.begin() + n);
    }
    return got;
}

std::vector<std::uint8_t> bytes(const std::string& text) {
    return {text.begin(), text.end()};
}

}  // namespace

TEST(UdpLink, RoundTripListenerRepliesToLastSender) {
    UdpLink listener("", 0);  // port 0: any free port
    ASSERT_TRUE(listener.open()) << listener.lastError();
    const int port = listener.localPort();
    ASSERT_GT(port, 0);

    // Before anyone wrote, output has nowhere to go: discarded, not an error.
    EXPECT_EQ(listener.write(bytes("early"), 10ms), 5);
    EXPECT_EQ(listener.bytesDiscarded(), 5u);

    UdpLink sender("127.0.0.1", port);
    ASSERT_TRUE(sender.open()) << sender.lastError();
    EXPECT_EQ(sender.write(bytes("hello imu"), 10ms), 9);
    EXPECT_EQ(readText(listener, 9), "hello imu");
    EXPECT_TRUE(listener.hasPeer());

    EXPECT_EQ(listener.write(bytes("hello station"), 10ms), 13);
    EXPECT_EQ(readText(sender, 13), "hello station");
    EXPECT_EQ(listener.counters().bytesIn, 9u);
    EXPECT_EQ(listener.counters().bytesOut, 13u);
}

TEST(UdpLink, BindConflictFailsWithClearError) {
    UdpLink first("", 0);
    ASSERT_TRUE(first.open());
    UdpLink second("", first.localPort());
    EXPECT_FALSE(second.open());
    EXPECT_NE(second.lastError().find(std::to_string(first.localPort())), std::string::npos)
        << second.lastError();
}
