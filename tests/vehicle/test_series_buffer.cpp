#include <gtest/gtest.h>

#include "vehicle/series_buffer.hpp"

using namespace imu::vehicle;

TEST(SeriesBuffer, KeepsTheNewestWhenFull) {
    SeriesBuffer b(5);
    for (int i = 0; i < 12; ++i) b.append(i, i * 10);
    ASSERT_EQ(b.size(), 5u);
    EXPECT_DOUBLE_EQ(b.at(0).t, 7);
    EXPECT_DOUBLE_EQ(b.at(4).value, 110);
}

TEST(SeriesBuffer, DropsOutOfOrderSamples) {
    SeriesBuffer b(5);
    b.append(2, 1);
    b.append(1, 1);
    EXPECT_EQ(b.size(), 1u);
    EXPECT_EQ(b.droppedOutOfOrder(), 1u);
}

TEST(SeriesBuffer, WindowCopyIsInclusiveAndOrdered) {
    SeriesBuffer b(100);
    for (int i = 0; i < 100; ++i) b.append(i * 0.1, i);
    std::vector<SeriesPoint> out;
    b.copyWindow(2.0 - 1e-9, 3.0 + 1e-9, 1000, out);
    ASSERT_EQ(out.size(), 11u);
    EXPECT_DOUBLE_EQ(out.front().value, 20);
    EXPECT_DOUBLE_EQ(out.back().value, 30);
}

TEST(SeriesBuffer, DecimationKeepsSpikesAndBoundsPoints) {
    SeriesBuffer b(10000);
    for (int i = 0; i < 10000; ++i) b.append(i * 0.001, i == 5000 ? 100.0 : 0.0);
    std::vector<SeriesPoint> out;
    b.copyWindow(0, 10, 200, out);
    EXPECT_LE(out.size(), 200u);
    double maxValue = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        maxValue = std::max(maxValue, out[i].value);
        if (i > 0) {
            EXPECT_GE(out[i].t, out[i - 1].t);
        }
    }
    EXPECT_DOUBLE_EQ(maxValue, 100.0);
}
