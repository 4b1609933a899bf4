#pragma once
// The cause of the last reset, kept in a .noinit RAM record across a system reset: a fault
// handler (or the watchdog's early warning) fills it and resets; the next boot reports it as a
// STATUSTEXT. Cold power-up leaves garbage there, which the magic and the check word reject.
#include <cstdint>

#include "drivers/fixed_text.hpp"
#include "port/cortexm/cortexm.hpp"

extern "C" {
// Bytes of stack used so far (high-water mark of the painted stack), and its size.
uint32_t imu_stack_used();
uint32_t imu_stack_size();
}

namespace imu::fw::cortexm {

enum class ResetCause : uint32_t {
    None = 0,
    HardFault = 1,
    MemManage = 2,
    BusFault = 3,
    UsageFault = 4,
    Watchdog = 5,  // the watchdog expired (its early interrupt, or the reset flag)
    Nmi = 6,
    Unexpected = 7,  // an interrupt without a handler
};

struct FaultRecord {
    uint32_t magic;
    uint32_t cause;
    uint32_t pc;
    uint32_t lr;
    uint32_t cfsr;
    uint32_t hfsr;
    uint32_t address;  // BFAR or MMFAR when valid
    uint32_t check;    // ~(magic ^ cause ^ pc ^ cfsr)
};

inline constexpr uint32_t kFaultMagic = 0xFA017EC0;

// Defined in runtime.cpp, placed in .noinit.
extern FaultRecord gFaultRecord;

inline uint32_t faultCheck(const FaultRecord& r) {
    return ~(r.magic ^ r.cause ^ r.pc ^ r.cfsr);
}

// Called from the fault handlers with the stacked exception frame (r0-r3, r12, lr, pc, xpsr).
[[noreturn]] inline void recordFaultAndReset(ResetCause cause, const uint32_t* frame) {
    FaultRecord& r = gFaultRecord;
    r.magic = kFaultMagic;
    r.cause = static_cast<uint32_t>(cause);
    r.pc = frame != nullptr ? frame[6] : 0;
    r.lr = frame != nullptr ? frame[5] : 0;
    r.cfsr = reg(kScbCfsr);
    r.hfsr = reg(kScbHfsr);
    r.address = (r.cfsr & (1u << 15)) ? reg(kScbBfar) : (r.cfsr & (1u << 7)) ? reg(kScbMmfar) : 0;
    r.check = faultCheck(r);
    systemReset();
}

inline const char* causeName(ResetCause c) {
    switch (c) {
        case ResetCause::HardFault:
            return "HardFault";
        case ResetCause::MemManage:
            return "MemManage";
        case ResetCause::BusFault:
            return "BusFault";
        case ResetCause::UsageFault:
            return "UsageFault";
        case ResetCause::Watchdog:
            return "watchdog";
        case ResetCause::Nmi:
            return "NMI";
        case ResetCause::Unexpected:
            return "unexpected IRQ";
        default:
            return "unknown";
    }
}

template <size_t N>
FixedText<N>& appendHex(FixedText<N>& t, uint32_t v) {
    t.append("0x");
    for (int shift = 28; shift >= 0; shift -= 4)
        t.appendChar("0123456789abcdef"[(v >> shift) & 0xF]);
    return t;
}

// The last fault as text ("reset by HardFault pc=0x... cfsr=0x..."), or false when the record
// is not valid. The record is cleared either way.
inline bool takeFaultReport(FixedText<50>& out) {
    FaultRecord& r = gFaultRecord;
    const bool valid = r.magic == kFaultMagic && r.check == faultCheck(r);
    if (valid) {
        const auto cause = static_cast<ResetCause>(r.cause);
        out.append("reset by ").append(causeName(cause));
        if (cause != ResetCause::Watchdog) {
            out.append(" pc=");
            appendHex(out, r.pc);
            out.append(" cfsr=");
            appendHex(out, r.cfsr);
        }
    }
    r.magic = 0;
    r.check = 0;
    return valid;
}

}  // namespace imu::fw::cortexm
