#pragma once
// Cortex-M3 core registers (ARMv7-M ARM, B3): SCB, SysTick, NVIC, DWT, and a few intrinsics.
// Shared by the STM32F103 and the QEMU (mps2-an385) ports.
#include <cstdint>

namespace imu::fw::cortexm {

inline volatile uint32_t& reg(uint32_t address) {
    return *reinterpret_cast<volatile uint32_t*>(address);
}

// System control block.
inline constexpr uint32_t kScbIcsr = 0xE000ED04;
inline constexpr uint32_t kScbVtor = 0xE000ED08;
inline constexpr uint32_t kScbAircr = 0xE000ED0C;
inline constexpr uint32_t kScbShcsr = 0xE000ED24;
inline constexpr uint32_t kScbCfsr = 0xE000ED28;
inline constexpr uint32_t kScbHfsr = 0xE000ED2C;
inline constexpr uint32_t kScbMmfar = 0xE000ED34;
inline constexpr uint32_t kScbBfar = 0xE000ED38;
inline constexpr uint32_t kScbDemcr = 0xE000EDFC;
inline constexpr uint32_t kIcsrPendstset = 1u << 26;

// SysTick.
inline constexpr uint32_t kSystCsr = 0xE000E010;
inline constexpr uint32_t kSystRvr = 0xE000E014;
inline constexpr uint32_t kSystCvr = 0xE000E018;

// NVIC.
inline constexpr uint32_t kNvicIser = 0xE000E100;
inline constexpr uint32_t kNvicIpr = 0xE000E400;

// DWT cycle counter (not modelled by QEMU).
inline constexpr uint32_t kDwtCtrl = 0xE0001000;
inline constexpr uint32_t kDwtCyccnt = 0xE0001004;

inline void enableIrq(unsigned irq, uint8_t priority) {
    reinterpret_cast<volatile uint8_t*>(kNvicIpr)[irq] = priority;
    reg(kNvicIser + 4 * (irq / 32)) = 1u << (irq % 32);
}

inline void disableInterrupts() {
    __asm volatile("cpsid i" ::: "memory");
}
inline void enableInterrupts() {
    __asm volatile("cpsie i" ::: "memory");
}
inline void waitForInterrupt() {
    __asm volatile("wfi" ::: "memory");
}
inline void dataBarrier() {
    __asm volatile("dsb" ::: "memory");
}

inline uint32_t primask() {
    uint32_t v;
    __asm volatile("mrs %0, primask" : "=r"(v));
    return v;
}

// Interrupts off for the scope (restores the previous state).
class CriticalSection {
  public:
    CriticalSection() : saved_(primask()) { disableInterrupts(); }
    ~CriticalSection() {
        if ((saved_ & 1u) == 0) enableInterrupts();
    }
    CriticalSection(const CriticalSection&) = delete;
    CriticalSection& operator=(const CriticalSection&) = delete;

  private:
    uint32_t saved_;
};

[[noreturn]] inline void systemReset() {
    dataBarrier();
    reg(kScbAircr) = (0x05FAu << 16) | (1u << 2);  // VECTKEY | SYSRESETREQ
    dataBarrier();
    for (;;) {
    }
}

}  // namespace imu::fw::cortexm
