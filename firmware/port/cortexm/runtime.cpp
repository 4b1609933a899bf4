// Bare-metal C/C++ runtime for the Cortex-M ports: reset handler (copy .data, zero .bss, run
// constructors, call main), fault handlers that record their cause, and stubs so that nothing
// from newlib's heap, stdio or the C++ exception runtime can be linked: _sbrk always fails, the
// atexit registrations do nothing (the firmware never returns), a pure virtual call faults.
#include <cerrno>
#include <cstddef>
#include <cstdint>

#include "port/cortexm/fault.hpp"

extern "C" {
extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();

// The stack is painted at reset so its high-water mark can be measured (imu_stack_used).
inline constexpr uint32_t kStackPaint = 0xA5A5A5A5u;
extern uint32_t _sstack, _estack;

[[noreturn]] void Reset_Handler() {
    uint32_t* sp;
    __asm volatile("mov %0, sp" : "=r"(sp));
    for (uint32_t* p = &_sstack; p < sp - 16; ++p) *p = kStackPaint;
    for (uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
    for (uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
    for (void (**f)() = __init_array_start; f < __init_array_end; ++f) (*f)();
    main();
    imu::fw::cortexm::systemReset();
}

uint32_t imu_stack_used() {
    const uint32_t* p = &_sstack;
    while (p < &_estack && *p == kStackPaint) ++p;
    return static_cast<uint32_t>(reinterpret_cast<const uint8_t*>(&_estack) -
                                 reinterpret_cast<const uint8_t*>(p));
}
uint32_t imu_stack_size() {
    return static_cast<uint32_t>(reinterpret_cast<const uint8_t*>(&_estack) -
                                 reinterpret_cast<const uint8_t*>(&_sstack));
}

// No heap: every allocation attempt fails (and the link check proves nothing calls malloc).
void* _sbrk(ptrdiff_t) {
    errno = ENOMEM;
    return reinterpret_cast<void*>(-1);
}

[[noreturn]] void _exit(int) {
    imu::fw::cortexm::systemReset();
}

void* __dso_handle = nullptr;
int __cxa_atexit(void (*)(void*), void*, void*) {
    return 0;
}
int __aeabi_atexit(void*, void (*)(void*), void*) {
    return 0;
}
[[noreturn]] void __cxa_pure_virtual() {
    __builtin_trap();
}

// Fault handlers: hand the stacked frame (MSP or PSP, from EXC_RETURN bit 2) to C++.
void imu_fault_entry(const uint32_t* frame, uint32_t cause) {
    imu::fw::cortexm::recordFaultAndReset(static_cast<imu::fw::cortexm::ResetCause>(cause), frame);
}

#define IMU_FAULT_HANDLER(name, cause)   \
    __attribute__((naked)) void name() { \
        __asm volatile(                  \
            "tst lr, #4\n"               \
            "ite eq\n"                   \
            "mrseq r0, msp\n"            \
            "mrsne r0, psp\n"            \
            "mov r1, #" #cause           \
            "\n"                         \
            "b imu_fault_entry\n");      \
    }

IMU_FAULT_HANDLER(HardFault_Handler, 1)
IMU_FAULT_HANDLER(MemManage_Handler, 2)
IMU_FAULT_HANDLER(BusFault_Handler, 3)
IMU_FAULT_HANDLER(UsageFault_Handler, 4)

// An interrupt nobody enabled, or NMI: recorded like a fault (the board may override NMI).
void Default_Handler() {
    imu::fw::cortexm::recordFaultAndReset(imu::fw::cortexm::ResetCause::Unexpected, nullptr);
}
}

namespace imu::fw::cortexm {
__attribute__((section(".noinit"))) FaultRecord gFaultRecord;
}

// No heap, so nothing is ever deleted; the simulated chips' virtual destructors still name
// operator delete (their deleting destructors), which would pull libstdc++'s deallocation (and
// newlib's heap) in.
void operator delete(void*) noexcept {
    __builtin_trap();
}
void operator delete(void*, std::size_t) noexcept {
    __builtin_trap();
}
