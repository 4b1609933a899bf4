// Host port pieces the application tests rely on: the baud-paced UART.
#include <gtest/gtest.h>

#include <vector>

#include "port/host/sim_clock.hpp"
#include "port/host/sim_uart.hpp"

namespace {

using namespace imu::fw;

TEST(SimUart, DrainsAtTheBaudRateAndNeverOverfills) {
    host::SimClock clock;
    host::SimUart uart(clock, 115200, 256);
    const std::vector<uint8_t> block(1000, 0x55);
    EXPECT_EQ(uart.writeSpace(), 256u);
    EXPECT_EQ(uart.write(block.data(), block.size()), 256u);
    EXPECT_EQ(uart.shortWrites(), 1u);
    EXPECT_EQ(uart.writeSpace(), 0u);
    clock.advance(10000);  // 10 ms at 115200 baud: 115 bytes
    EXPECT_EQ(uart.writeSpace(), 115u);
    EXPECT_EQ(uart.takeTransmitted().size(), 115u);
    // One second of writing only what fits: the wire carries 11520 bytes/s, and every byte the
    // UART accepted is on the wire or still in its buffer.
    const size_t queuedBefore = 256 - uart.writeSpace();
    size_t sent = 0;
    for (int ms = 0; ms < 1000; ++ms) {
        clock.advance(1000);
        sent += uart.write(block.data(), uart.writeSpace());
    }
    const auto wire = uart.takeTransmitted();
    const size_t queuedAfter = 256 - uart.writeSpace();
    // 1 s at 10 bits per byte; each drain rounds its bytes' time down to whole microseconds
    // (86 of 86.8 us), so the simulated wire runs up to 1 % fast (11529 here).
    EXPECT_NEAR(static_cast<double>(wire.size()), 11520.0, 0.01 * 11520.0);
    EXPECT_EQ(queuedBefore + sent, wire.size() + queuedAfter);
    EXPECT_NEAR(static_cast<double>(sent), 11520.0, 256.0);  // accepted as fast as it drains
    EXPECT_EQ(uart.shortWrites(), 1u);
    const uint8_t rx[] = {1, 2, 3};
    uart.inject(rx, sizeof rx);
    uint8_t out[8];
    EXPECT_EQ(uart.read(out, sizeof out), 3u);
    EXPECT_EQ(uart.read(out, sizeof out), 0u);
}

}  // namespace
