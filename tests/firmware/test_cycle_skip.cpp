// The 100 Hz loop when it comes back late (a long flash write on the board, a host too busy to
// run QEMU): it starts again from then, and every cycle that never ran is counted and reported
// as NAMED_VALUE_INT CYC_SKIP with the cost figures, so a gap in the stream is explained.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "app/firmware_app.hpp"
#include "port/host/ram_nvm.hpp"
#include "port/host/sim_clock.hpp"
#include "port/host/sim_i2c_bus.hpp"
#include "port/host/sim_uart.hpp"
#include "protocol/parser.hpp"

namespace {

using namespace imu;
using namespace imu::fw;

class FixedCycleCounter final : public hal::CycleCounter {
  public:
    uint32_t cycles() const override { return count_ += 1000; }
    uint32_t targetHz() const override { return 72000000; }

  private:
    mutable uint32_t count_ = 0;
};

struct Board {
    host::SimClock clock;
    host::SimI2cBus bus;  // no chips: the readings fail, the loop still runs
    host::SimUart com1{clock, 9600};
    host::SimUart com2{clock, 921600, 8192};
    host::RamNvm nvm{4096};
    FixedCycleCounter counter;
    app::FirmwareApp app{app::FirmwareHal{bus, com1, com2, clock, nvm, &counter}};

    void runFor(uint64_t us) {
        for (uint64_t t = 0; t < us; t += 1000) {
            clock.advance(1000);
            app.poll();
        }
    }

    // The last CYC_SKIP value COM2 carried (-1: none).
    int lastReportedSkips() {
        int value = -1;
        mavlink::Parser parser;
        const auto bytes = com2.takeTransmitted();
        parser.feed(std::span<const uint8_t>(bytes), [&](const mavlink::Frame& f) {
            if (auto n = f.as<mavlink::msg::NamedValueInt>()) {
                if (std::strncmp(n->valueName.data(), "CYC_SKIP", n->valueName.size()) == 0)
                    value = n->value;
            }
        });
        return value;
    }
};

TEST(FirmwareLoop, LateReturnCountsTheCyclesThatNeverRan) {
    Board b;
    b.app.boot();
    b.runFor(2000000);
    EXPECT_EQ(b.app.counters().cyclesSkipped, 0u);
    EXPECT_EQ(b.lastReportedSkips(), 0);
    const uint32_t cyclesBefore = b.app.counters().cycles;
    // The last poll ran the cycle due then. 35 ms without a poll: the cycles due at +10, +20
    // and +30 ms become one cycle at +35 ms, so two never ran.
    b.clock.advance(35000);
    b.app.poll();
    EXPECT_EQ(b.app.counters().cyclesSkipped, 2u);
    b.runFor(1100000);  // past the next once-a-second report
    EXPECT_EQ(b.lastReportedSkips(), 2);
    EXPECT_EQ(b.app.counters().cyclesSkipped, 2u);
    // The late cycle and 110 more in the next 1.1 s: the loop runs at 100 Hz again.
    EXPECT_NEAR(static_cast<double>(b.app.counters().cycles - cyclesBefore), 111.0, 1.0);
}

}  // namespace
