// The firmware on QEMU's mps2-an385 (Cortex-M3): the same FirmwareApp as on the STM32F103, with
// the GY-85 and the u-blox simulated in-process, COM2 on UART0, the parameter flash in a host
// file (semihosting) and the CMSDK watchdog. Run with -icount shift=0 so that one nanosecond of
// virtual time is one instruction: the cycle counter (SysTick at 25 MHz, 40 instructions a
// count) then counts instructions, reported as EKF_INSN / CYC_INSN and SYS_STATUS.load as the
// share of a 72 MHz STM32F103's cycle.
//
//   qemu-system-arm -M mps2-an385 -icount shift=0 -kernel imu-firmware-qemu.elf
//       -semihosting-config enable=on,target=native -append "--motion tumble --storage p.bin"
// Test hooks (-append): --fault-at S (a bus fault S seconds after boot), --hang-at S (a hang the
// watchdog ends); once per QEMU run, the next boot reports the cause.
#include <cstdint>

#include "app/firmware_app.hpp"
#include "app/mounting.hpp"
#include "port/cortexm/cortexm.hpp"
#include "port/cortexm/fault.hpp"
#include "port/cortexm/systick_clock.hpp"
#include "port/host/sim_adxl345.hpp"
#include "port/host/sim_hmc5883l.hpp"
#include "port/host/sim_i2c_bus.hpp"
#include "port/host/sim_itg3205.hpp"
#include "port/qemu/cmsdk_uart.hpp"
#include "port/qemu/file_flash.hpp"
#include "port/qemu/semihosting.hpp"
#include "port/qemu/sim_motion.hpp"
#include "port/qemu/sim_ublox.hpp"

namespace imu::fw::qemu {
namespace {

constexpr uint32_t kSysClkHz = 25000000;  // mps2 SYSCLK: SysTick, UARTs, watchdog
constexpr uint32_t kInsnPerCount = 1000000000u / kSysClkHz;
constexpr uint32_t kTargetHz = 72000000;  // the STM32F103 the load is reported for

// CMSDK APB watchdog (0x40008000): the first expiry raises NMI (we record it and reset), the
// second would reset the machine by itself.
constexpr uint32_t kWdogBase = 0x40008000;
void watchdogStart(uint32_t timeoutMs) {
    cortexm::reg(kWdogBase + 0xC00) = 0x1ACCE551;  // unlock
    cortexm::reg(kWdogBase + 0x00) = kSysClkHz / 1000 * timeoutMs;
    cortexm::reg(kWdogBase + 0x08) = 0x3;  // INTEN | RESEN
    cortexm::reg(kWdogBase + 0xC00) = 0;
}
void watchdogFeed() {
    cortexm::reg(kWdogBase + 0xC00) = 0x1ACCE551;
    cortexm::reg(kWdogBase + 0x0C) = 1;  // INTCLR: clears and reloads
    cortexm::reg(kWdogBase + 0xC00) = 0;
}

cortexm::SysTickClock gClock(kSysClkHz, 100);
CmsdkUart gCom2(0x40004000, 0, 1);

class IcountCycles final : public hal::CycleCounter {
  public:
    uint32_t cycles() const override {
        return static_cast<uint32_t>(gClock.counts() * kInsnPerCount);
    }
    uint32_t targetHz() const override { return kTargetHz; }
};

// Runs exactly 100,001 instructions and returns what the counter saw: 100,000 plus the
// counter's own few dozen when QEMU counts instructions (-icount shift=0), anything else without.
uint32_t measureKnownLoop(const hal::CycleCounter& counter) {
    const uint32_t start = counter.cycles();
    uint32_t n = 50000;
    __asm volatile(
        "1: subs %0, %0, #1\n"
        "   bne 1b\n"
        : "+r"(n)
        :
        : "cc");
    return counter.cycles() - start;
}

struct Options {
    Motion motion = Motion::Static;
    uint32_t seed = 1;
    uint32_t faultAtMs = 0;  // test hooks: a bus fault (HardFault) ...
    uint32_t hangAtMs = 0;   // ... or a hang (the watchdog) this long after boot, once per run
    char storage[160] = {};
};

bool same(const char* a, const char* b) {
    while (*a != '\0' && *a == *b) ++a, ++b;
    return *a == *b;
}

uint32_t number(const char* s) {
    uint32_t v = 0;
    for (; *s >= '0' && *s <= '9'; ++s) v = v * 10 + uint32_t(*s - '0');
    return v;
}

// Set once a test hook has fired, kept across the reset it causes (QEMU zeroes RAM only at start).
__attribute__((section(".noinit"))) uint32_t gHookFired;
constexpr uint32_t kHookFiredMagic = 0x4F4B4F4B;

// The test hooks: a load from unmapped memory (a precise bus fault, escalated to HardFault), or
// spinning with the watchdog unfed.
void testHooks(const Options& o, uint64_t nowUs) {
    if (gHookFired == kHookFiredMagic) return;
    const uint64_t ms = nowUs / 1000;
    if (o.faultAtMs > 0 && ms >= o.faultAtMs) {
        gHookFired = kHookFiredMagic;
        (void)*reinterpret_cast<volatile uint32_t*>(0xF0000000u);
    }
    if (o.hangAtMs > 0 && ms >= o.hangAtMs) {
        gHookFired = kHookFiredMagic;
        for (;;) {
        }
    }
}

// "--motion static|ratetable|tumble --seed N --storage PATH" from -append.
Options parseOptions() {
    Options o;
    static char line[256];
    if (!semihosting::commandLine(line, sizeof line)) return o;
    char* words[16];
    int count = 0;
    for (char* p = line; *p != '\0' && count < 16;) {
        while (*p == ' ') *p++ = '\0';
        if (*p == '\0') break;
        words[count++] = p;
        while (*p != '\0' && *p != ' ') ++p;
    }
    for (int i = 0; i + 1 < count; ++i) {
        const char* value = words[i + 1];
        if (same(words[i], "--motion")) {
            o.motion = same(value, "tumble")      ? Motion::Tumble
                       : same(value, "ratetable") ? Motion::RateTable
                                                  : Motion::Static;
        } else if (same(words[i], "--seed")) {
            o.seed = number(value);
        } else if (same(words[i], "--fault-at")) {
            o.faultAtMs = number(value) * 1000;
        } else if (same(words[i], "--hang-at")) {
            o.hangAtMs = number(value) * 1000;
        } else if (same(words[i], "--storage")) {
            size_t k = 0;
            for (; value[k] != '\0' && k + 1 < sizeof o.storage; ++k) o.storage[k] = value[k];
            o.storage[k] = '\0';
        }
    }
    return o;
}

// The GY-85 on a simulated I2C bus (the host port's chip models: register maps only).
struct SimBoard {
    host::SimI2cBus bus;
    host::SimItg3205 gyro;
    host::SimAdxl345 accel;
    host::SimHmc5883l mag;
    SimUblox gps;
    SimMotion motion;
    uint64_t nextStepUs = 0;

    explicit SimBoard(const Options& o) : motion(o.motion, o.seed) {
        bus.attach(drivers::itg3205::kAddress, gyro);
        bus.attach(drivers::adxl345::kAddress, accel);
        bus.attach(drivers::hmc5883l::kAddress, mag);
    }

    // The chips' registers and the GPS line up to `nowUs` (outside the measured cycle).
    void advance(uint64_t nowUs) {
        while (nowUs >= nextStepUs) {
            nextStepUs += 10000;
            const BodyCounts c = motion.step();
            const auto& m = app::kGy85Mounting;
            const auto g = app::chipFromBodyCounts(m.gyro, c.gyro);
            gyro.setRaw(c.gyroTemperature, g[0], g[1], g[2]);
            const auto a = app::chipFromBodyCounts(m.accel, c.accel);
            accel.setRaw(a[0], a[1], a[2]);
            const auto h = app::chipFromBodyCounts(m.mag, c.mag, gy85::hmc5883l::kOverflow);
            mag.setRaw(h[0], h[1], h[2]);
        }
        gps.advance(nowUs);
    }
};

}  // namespace
}  // namespace imu::fw::qemu

using namespace imu::fw;

extern "C" void SysTick_Handler() {
    qemu::gClock.tick();
}
extern "C" void Uart0Rx_Handler() {
    qemu::gCom2.onRx();
}
extern "C" void Uart0Tx_Handler() {
    qemu::gCom2.onTx();
}
extern "C" void Nmi_Handler() {
    cortexm::recordFaultAndReset(cortexm::ResetCause::Watchdog, nullptr);
}

int main() {
    static qemu::Options options = qemu::parseOptions();
    static qemu::SimBoard board(options);
    static qemu::FileFlash flash;
    const bool flashOk = flash.open(options.storage);
    static qemu::IcountCycles cycles;

    qemu::gClock.start();
    qemu::gCom2.start(qemu::kSysClkHz, 921600);
    qemu::watchdogStart(500);
    board.advance(0);

    static app::FirmwareApp firmware(
        app::FirmwareHal{board.bus, board.gps, qemu::gCom2, qemu::gClock, flash, &cycles});
    firmware.boot();
    FixedText<50> fault;
    if (cortexm::takeFaultReport(fault))
        firmware.report(imu::mavlink::MAV_SEVERITY_CRITICAL, fault.c_str());
    if (!flashOk) firmware.report(imu::mavlink::MAV_SEVERITY_ERROR, "param flash file not opened");
    {
        const uint32_t measured = qemu::measureKnownLoop(cycles);
        FixedText<50> t;
        t.append("icount check: 100000 insn loop = ").appendUnsigned(measured);
        const bool ok = measured >= 100000 && measured <= 100400;
        firmware.report(ok ? imu::mavlink::MAV_SEVERITY_INFO : imu::mavlink::MAV_SEVERITY_WARNING,
                        t.c_str());
    }

    uint64_t nextStackReportUs = 0;
    for (;;) {
        const uint64_t nowUs = qemu::gClock.micros();
        if (nowUs >= nextStackReportUs) {  // the painted stack's high-water mark, once a second
            nextStackReportUs = nowUs + 1000000;
            firmware.sendNamedInt(static_cast<uint32_t>(nowUs / 1000), "STACK_MAX",
                                  imu_stack_used());
        }
        board.advance(nowUs);
        qemu::testHooks(options, nowUs);
        firmware.poll();
        qemu::watchdogFeed();
        cortexm::waitForInterrupt();
    }
}

// Vector table: 16 core exceptions, then the mps2-an385's 32 interrupts.
extern "C" {
extern uint32_t _estack;
void Reset_Handler();
void HardFault_Handler();
void MemManage_Handler();
void BusFault_Handler();
void UsageFault_Handler();
void Default_Handler();

__attribute__((section(".isr_vector"), used)) void (*const gVectors[16 + 32])() = {
    reinterpret_cast<void (*)()>(&_estack),
    Reset_Handler,
    Nmi_Handler,
    HardFault_Handler,
    MemManage_Handler,
    BusFault_Handler,
    UsageFault_Handler,
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    Default_Handler,  // SVCall
    Default_Handler,  // DebugMonitor
    nullptr,
    Default_Handler,  // PendSV
    SysTick_Handler,
    Uart0Rx_Handler,  // IRQ 0
    Uart0Tx_Handler,  // IRQ 1
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
};
}
