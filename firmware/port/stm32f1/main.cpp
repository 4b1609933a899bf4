// The firmware on an STM32F103C8 "Blue Pill" (Cortex-M3, 72 MHz, no FPU), register level.
//   clocks   8 MHz HSE x 9 = 72 MHz (APB1 36 MHz, APB2 72 MHz), flash 2 wait states;
//            without a crystal HSI/2 x 16 = 64 MHz, reported at boot
//   loop     SysTick 100 Hz (the hal::Clock); DWT cycle counter for EKF_INSN / CYC_INSN
//            (cycles here, instructions under QEMU)
//   I2C1     PB6 SCL, PB7 SDA, 400 kHz: the GY-85 (ITG-3205 0x68, ADXL345 0x53, HMC5883L 0x1E)
//   USART1   PA10 RX (PA9 TX), 9600 baud: COM1, the u-blox GPS
//   USART2   PA2 TX, PA3 RX, 921600 baud: COM2, MAVLink
//   flash    parameters in the last two 1 KB pages (0x0800F800)
//   IWDG     0.5 s; a watchdog or fault reset is reported on the next boot (STATUSTEXT)
#include <cstdint>

#include "app/firmware_app.hpp"
#include "port/cortexm/cortexm.hpp"
#include "port/cortexm/fault.hpp"
#include "port/cortexm/systick_clock.hpp"
#include "port/stm32f1/flash_nvm.hpp"
#include "port/stm32f1/i2c_master.hpp"
#include "port/stm32f1/registers.hpp"
#include "port/stm32f1/usart.hpp"

namespace imu::fw::stm32f1 {
namespace {

struct Clocks {
    uint32_t core;
    uint32_t pclk1;
    uint32_t pclk2;
    bool crystal;
};

// RM0008 7.2: HSE on, PLL x9, flash latency 2 (48-72 MHz), AHB /1, APB1 /2, APB2 /1.
Clocks startClocks() {
    reg(kRccCr) = reg(kRccCr) | kRccCrHseOn;
    bool hse = false;
    for (uint32_t i = 0; i < 200000 && !hse; ++i) hse = (reg(kRccCr) & kRccCrHseRdy) != 0;
    reg(kFlashAcr) = (1u << 4) | 2u;  // prefetch, 2 wait states
    const uint32_t pllmul = hse ? (9 - 2) : (16 - 2);
    reg(kRccCfgr) = (pllmul << 18) | (hse ? (1u << 16) : 0u) | (4u << 8);  // PLLSRC, PPRE1 /2
    reg(kRccCr) = reg(kRccCr) | kRccCrPllOn;
    while ((reg(kRccCr) & kRccCrPllRdy) == 0) {
    }
    reg(kRccCfgr) = (reg(kRccCfgr) & ~3u) | 2u;  // SW = PLL
    while (((reg(kRccCfgr) >> 2) & 3u) != 2u) {
    }
    const uint32_t core = hse ? 72000000u : 64000000u;
    return {core, core / 2, core, hse};
}

void startCycleCounter() {
    reg(cortexm::kScbDemcr) = reg(cortexm::kScbDemcr) | (1u << 24);  // TRCENA
    reg(cortexm::kDwtCyccnt) = 0;
    reg(cortexm::kDwtCtrl) = reg(cortexm::kDwtCtrl) | 1u;  // CYCCNTENA
}

// IWDG from the LSI (~40 kHz): /32, 625 counts = 0.5 s.
void watchdogStart() {
    reg(kIwdgKr) = 0x5555;
    reg(kIwdgPr) = 3;
    reg(kIwdgRlr) = 625;
    reg(kIwdgKr) = 0xAAAA;
    reg(kIwdgKr) = 0xCCCC;
}
void watchdogFeed() {
    reg(kIwdgKr) = 0xAAAA;
}

class DwtCycles final : public hal::CycleCounter {
  public:
    explicit DwtCycles(uint32_t hz) : hz_(hz) {}
    uint32_t cycles() const override { return reg(cortexm::kDwtCyccnt); }
    uint32_t targetHz() const override { return hz_; }

  private:
    uint32_t hz_;
};

cortexm::SysTickClock* gClock = nullptr;
Usart<1024, 128>* gCom2 = nullptr;
Usart<16, 256>* gCom1 = nullptr;

}  // namespace
}  // namespace imu::fw::stm32f1

using namespace imu::fw;
using namespace imu::fw::stm32f1;

extern "C" void SysTick_Handler() {
    if (gClock != nullptr) gClock->tick();
}
extern "C" void Usart1_Handler() {
    if (gCom1 != nullptr) gCom1->onInterrupt();
}
extern "C" void Usart2_Handler() {
    if (gCom2 != nullptr) gCom2->onInterrupt();
}

int main() {
    const uint32_t resetFlags = reg(kRccCsr);
    reg(kRccCsr) = reg(kRccCsr) | kRccCsrRmvf;
    const Clocks clocks = startClocks();
    startCycleCounter();

    reg(kRccApb2enr) = reg(kRccApb2enr) | kApb2Afio | kApb2GpioA | kApb2GpioB | kApb2Usart1;
    reg(kRccApb1enr) = reg(kRccApb1enr) | kApb1Usart2 | kApb1I2c1;
    configurePin(kGpioA, 9, kPinAfPushPull);      // USART1 TX
    configurePin(kGpioA, 10, kPinInputFloating);  // USART1 RX
    configurePin(kGpioA, 2, kPinAfPushPull);      // USART2 TX
    configurePin(kGpioA, 3, kPinInputFloating);   // USART2 RX

    static cortexm::SysTickClock clock(clocks.core, 100);
    static Usart<1024, 128> com2(kUsart2, kIrqUsart2);
    static Usart<16, 256> com1(kUsart1, kIrqUsart1);
    static I2cMaster i2c(clocks.pclk1, clocks.core);
    static FlashNvm flash;
    static DwtCycles cycles(clocks.core);
    gClock = &clock;
    gCom2 = &com2;
    gCom1 = &com1;

    clock.start();
    com2.start(clocks.pclk1, 921600);
    com1.start(clocks.pclk2, 9600);
    i2c.start();
    watchdogStart();

    static app::FirmwareApp firmware(app::FirmwareHal{i2c, com1, com2, clock, flash, &cycles});
    firmware.boot();
    FixedText<50> fault;
    if (cortexm::takeFaultReport(fault)) {
        firmware.report(imu::mavlink::MAV_SEVERITY_CRITICAL, fault.c_str());
    } else if (resetFlags & kRccCsrIwdgRstf) {
        firmware.report(imu::mavlink::MAV_SEVERITY_CRITICAL, "reset by watchdog");
    }
    if (!clocks.crystal)
        firmware.report(imu::mavlink::MAV_SEVERITY_WARNING, "no 8 MHz crystal: HSI, 64 MHz");

    uint64_t nextStackReportUs = 0;
    for (;;) {
        const uint64_t nowUs = clock.micros();
        if (nowUs >= nextStackReportUs) {  // the painted stack's high-water mark, once a second
            nextStackReportUs = nowUs + 1000000;
            firmware.sendNamedInt(static_cast<uint32_t>(nowUs / 1000), "STACK_MAX",
                                  imu_stack_used());
        }
        firmware.poll();
        watchdogFeed();
        cortexm::waitForInterrupt();
    }
}

// Vector table: 16 core exceptions, then the 43 interrupts of a medium-density STM32F103.
extern "C" {
extern uint32_t _estack;
void Reset_Handler();
void HardFault_Handler();
void MemManage_Handler();
void BusFault_Handler();
void UsageFault_Handler();
void Default_Handler();

#define D Default_Handler
__attribute__((section(".isr_vector"), used)) void (*const gVectors[16 + kIrqCount])() = {
    reinterpret_cast<void (*)()>(&_estack),
    Reset_Handler,
    D,
    HardFault_Handler,
    MemManage_Handler,
    BusFault_Handler,
    UsageFault_Handler,
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    D,
    D,
    nullptr,
    D,
    SysTick_Handler,
    D,
    D,
    D,
    D,
    D,
    D,
    D,
    D,
    D,
    D,  // IRQ 0-9
    D,
    D,
    D,
    D,
    D,
    D,
    D,
    D,
    D,
    D,  // IRQ 10-19
    D,
    D,
    D,
    D,
    D,
    D,
    D,
    D,
    D,
    D,  // IRQ 20-29
    D,
    D,
    D,
    D,
    D,
    D,
    D,               // IRQ 30-36
    Usart1_Handler,  // IRQ 37
    Usart2_Handler,  // IRQ 38
    D,
    D,
    D,
    D,  // IRQ 39-42
};
#undef D
}
