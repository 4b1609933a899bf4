#pragma once
// hal::Clock from SysTick: the interrupt counts periods, the current value gives the fraction.
// Board code calls tick() from SysTick_Handler. The SysTick runs from the core clock
// (CLKSOURCE = 1), `coreHz` counts per second; one period is coreHz / tickHz counts.
#include <cstdint>

#include "hal/clock.hpp"
#include "port/cortexm/cortexm.hpp"

namespace imu::fw::cortexm {

class SysTickClock final : public hal::Clock {
  public:
    SysTickClock(uint32_t coreHz, uint32_t tickHz) : coreHz_(coreHz), period_(coreHz / tickHz) {}

    void start() {
        reg(kSystRvr) = period_ - 1;
        reg(kSystCvr) = 0;
        reg(kSystCsr) = 0x7;  // CLKSOURCE core | TICKINT | ENABLE
    }

    void tick() { ticks_ = ticks_ + 1; }
    uint32_t ticks() const { return ticks_; }

    // Core clock counts since start() (64 bits: no wrap in practice).
    uint64_t counts() const {
        for (;;) {
            const uint32_t before = ticks_;
            const uint32_t value = reg(kSystCvr);
            const bool pending = (reg(kScbIcsr) & kIcsrPendstset) != 0;
            if (ticks_ != before) continue;
            uint64_t periods = before;
            // Wrapped after the counter was read but before the interrupt ran: count it here.
            if (pending && value > period_ / 2) ++periods;
            return periods * period_ + (period_ - 1 - value);
        }
    }

    uint64_t micros() const override { return counts() * 1000000u / coreHz_; }

    uint32_t coreHz() const { return coreHz_; }
    uint32_t period() const { return period_; }

  private:
    uint32_t coreHz_;
    uint32_t period_;
    volatile uint32_t ticks_{0};
};

}  // namespace imu::fw::cortexm
