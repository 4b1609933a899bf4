#include <gtest/gtest.h>

#include <numeric>
#include <thread>

#include "link/byte_queue.hpp"
#include "link/link_runner.hpp"
#include "link_test_util.hpp"

using namespace imu::link;
using namespace std::chrono_literals;

TEST(ByteQueue, DropsOldestWhenFull) {
    ByteQueue q(8);
    std::vector<std::uint8_t> data(6);
    std::iota(data.begin(), data.end(), 0);
    EXPECT_EQ(q.pushDroppingOldest(data), 0u);
    EXPECT_EQ(q.pushDroppingOldest(data), 4u);  // 12 bytes into 8: the 4 oldest go
    std::vector<std::uint8_t> out;
    EXPECT_EQ(q.popInto(out, 100), 8u);
    EXPECT_EQ(out, (std::vector<std::uint8_t>{4, 5, 0, 1, 2, 3, 4, 5}));
    EXPECT_TRUE(q.empty());
}

TEST(ByteQueue, OversizedPushKeepsTheNewest) {
    ByteQueue q(4);
    std::vector<std::uint8_t> data(10);
    std::iota(data.begin(), data.end(), 0);
    EXPECT_EQ(q.pushDroppingOldest(data), 6u);
    std::vector<std::uint8_t> out;
    q.popInto(out, 10);
    EXPECT_EQ(out, (std::vector<std::uint8_t>{6, 7, 8, 9}));
}

TEST(ByteQueue, TryPushIsAllOrNothingAndWraps) {
    ByteQueue q(5);
    const std::vector<std::uint8_t> three{1, 2, 3};
    EXPECT_TRUE(q.tryPush(three));
    EXPECT_FALSE(q.tryPush(three));
    EXPECT_EQ(q.size(), 3u);
    q.drop(2);
    EXPECT_TRUE(q.tryPush(three));  // wraps around the end of the ring
    std::array<std::uint8_t, 8> peeked{};
    EXPECT_EQ(q.peek(peeked), 4u);
    EXPECT_EQ(peeked[0], 3);
    EXPECT_EQ(peeked[1], 1);
    EXPECT_EQ(peeked[3], 3);
}

// A producer much faster than the (absent) consumer: the inbound queue stays at its capacity,
// keeps the newest bytes, and counts every byte it dropped.
TEST(LinkRunnerQueue, InboundIsBoundedAndCountsDrops) {
    std::uint8_t next = 0;
    auto fake = std::make_unique<test::FakeLink>([&](int) {
        std::vector<std::uint8_t> chunk(512);
        for (auto& b : chunk) b = next++;
        return chunk;
    });
    LinkRunnerOptions options;
    options.inboundCapacity = 1000;
    LinkRunner runner(std::move(fake), options);
    runner.start();
    ASSERT_TRUE(runner.waitForState(LinkState::Open, 2s));
    while (runner.counters().bytesIn < 20000) std::this_thread::sleep_for(5ms);
    runner.stop();

    const auto counters = runner.counters();
    EXPECT_EQ(runner.pendingInbound(), 1000u);
    EXPECT_EQ(counters.inboundDropped + runner.pendingInbound(), counters.bytesIn);
    std::vector<std::uint8_t> out;
    runner.receive(out);
    for (std::size_t i = 1; i < out.size(); ++i) {
        ASSERT_EQ(static_cast<std::uint8_t>(out[i - 1] + 1), out[i]) << "not contiguous at " << i;
    }
    std::printf("bounded inbound: %llu bytes in, %llu dropped, %zu kept\n",
                static_cast<unsigned long long>(counters.bytesIn),
                static_cast<unsigned long long>(counters.inboundDropped), out.size());
}

TEST(LinkRunnerQueue, OutboundRefusesWhatDoesNotFit) {
    auto fake = std::make_unique<test::FakeLink>([](int) { return std::vector<std::uint8_t>{}; },
                                                 /*acceptsWrites=*/false);
    LinkRunnerOptions options;
    options.outboundCapacity = 100;
    LinkRunner runner(std::move(fake), options);
    runner.start();
    ASSERT_TRUE(runner.waitForState(LinkState::Open, 2s));
    const std::vector<std::uint8_t> message(40, 0xAA);
    EXPECT_TRUE(runner.send(message));
    EXPECT_TRUE(runner.send(message));
    EXPECT_FALSE(runner.send(message));  // 120 > 100: refused whole
    EXPECT_EQ(runner.counters().outboundRefused, 40u);
    runner.stop();
}

TEST(LinkRunnerQueue, OutboundBytesReachTheLink) {
    auto fake = std::make_unique<test::FakeLink>([](int) { return std::vector<std::uint8_t>{}; });
    auto* raw = fake.get();
    LinkRunner runner(std::move(fake));
    runner.start();
    ASSERT_TRUE(runner.waitForState(LinkState::Open, 2s));
    const std::vector<std::uint8_t> message{1, 2, 3, 4, 5};
    ASSERT_TRUE(runner.send(message));
    for (int i = 0; i < 200 && raw->writtenCopy().size() < 5; ++i) std::this_thread::sleep_for(5ms);
    EXPECT_EQ(raw->writtenCopy(), message);
    runner.stop();
    EXPECT_EQ(runner.counters().bytesOut, 5u);
}
