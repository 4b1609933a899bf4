#include <gtest/gtest.h>

#include <thread>

#include "vehicle/sample_tap.hpp"
#include "vehicle/vehicle.hpp"

namespace imu::vehicle {
namespace {

TEST(SampleTap, EachReaderGetsEverySampleOnce) {
    SampleTap<int> tap(8);
    std::uint64_t a = 0, b = tap.cursorAtEnd();
    for (int i = 0; i < 5; ++i) tap.push(i);
    std::vector<int> outA, outB;
    EXPECT_EQ(tap.readSince(a, outA), 0u);
    EXPECT_EQ(outA, (std::vector<int>{0, 1, 2, 3, 4}));
    tap.push(5);
    EXPECT_EQ(tap.readSince(a, outA), 0u);
    EXPECT_EQ(outA.back(), 5);
    EXPECT_EQ(tap.readSince(b, outB), 0u);
    EXPECT_EQ(outB.size(), 6u);
    EXPECT_EQ(tap.readSince(b, outB), 0u);
    EXPECT_EQ(outB.size(), 6u);
}

TEST(SampleTap, SlowReaderIsToldWhatItLost) {
    SampleTap<int> tap(4);
    std::uint64_t cursor = 0;
    for (int i = 0; i < 10; ++i) tap.push(i);
    std::vector<int> out;
    EXPECT_EQ(tap.readSince(cursor, out), 6u);
    EXPECT_EQ(out, (std::vector<int>{6, 7, 8, 9}));
    EXPECT_EQ(cursor, 10u);
}

TEST(SampleTap, ConcurrentPushAndReadLoseNothingWithinCapacity) {
    SampleTap<int> tap(100000);
    constexpr int kCount = 50000;
    std::thread producer([&] {
        for (int i = 0; i < kCount; ++i) tap.push(i);
    });
    std::vector<int> out;
    std::uint64_t cursor = 0, lost = 0;
    while (out.size() < std::size_t(kCount)) lost += tap.readSince(cursor, out);
    producer.join();
    EXPECT_EQ(lost, 0u);
    for (int i = 0; i < kCount; ++i) ASSERT_EQ(out[std::size_t(i)], i);
}

TEST(SampleTap, VehicleTapsEveryRawAndScaledImu) {
    Vehicle v;
    std::uint64_t raw = 0, scaled = 0;
    for (int i = 0; i < 30; ++i) {
        RawImuInput r;
        r.timeS = i * 0.01;
        r.mag = {int16_t(i), 0, 0};
        v.ingest(r, i * 0.01);
        v.ingest(ScaledImuInput{}, i * 0.01);
    }
    std::vector<Received<RawImuInput>> rs;
    std::vector<Received<ScaledImuInput>> ss;
    v.rawImuTap().readSince(raw, rs);
    v.scaledImuTap().readSince(scaled, ss);
    ASSERT_EQ(rs.size(), 30u);
    EXPECT_EQ(ss.size(), 30u);
    EXPECT_EQ(rs[29].value.mag[0], 29);
    EXPECT_DOUBLE_EQ(rs[29].now, 0.29);
}

}  // namespace
}  // namespace imu::vehicle
