#pragma once
// ARM semihosting (bkpt 0xab), enabled by QEMU's -semihosting-config enable=on,target=native:
// the command line (-append) and host files for the emulated board's parameter flash.
#include <cstddef>
#include <cstdint>

namespace imu::fw::qemu::semihosting {

enum Op : uint32_t {
    kOpen = 0x01,
    kClose = 0x02,
    kWrite = 0x05,
    kRead = 0x06,
    kSeek = 0x0A,
    kFlen = 0x0C,
    kGetCmdline = 0x15,
};

inline int32_t call(uint32_t op, const void* args) {
    register uint32_t r0 __asm("r0") = op;
    register const void* r1 __asm("r1") = args;
    __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return static_cast<int32_t>(r0);
}

inline size_t length(const char* s) {
    size_t n = 0;
    while (s[n] != '\0') ++n;
    return n;
}

// Modes: 3 = "r+b", 7 = "w+b". Returns a handle or -1.
inline int32_t open(const char* path, uint32_t mode) {
    const uint32_t args[3] = {reinterpret_cast<uint32_t>(path), mode, length(path)};
    return call(kOpen, args);
}
inline bool seek(int32_t fd, uint32_t position) {
    const uint32_t args[2] = {static_cast<uint32_t>(fd), position};
    return call(kSeek, args) == 0;
}
// True when all `n` bytes were transferred.
inline bool write(int32_t fd, const void* data, size_t n) {
    const uint32_t args[3] = {static_cast<uint32_t>(fd), reinterpret_cast<uint32_t>(data), n};
    return call(kWrite, args) == 0;
}
inline bool read(int32_t fd, void* data, size_t n) {
    const uint32_t args[3] = {static_cast<uint32_t>(fd), reinterpret_cast<uint32_t>(data), n};
    return call(kRead, args) == 0;
}
inline int32_t fileLength(int32_t fd) {
    const uint32_t args[1] = {static_cast<uint32_t>(fd)};
    return call(kFlen, args);
}
// The command line into `buffer` (NUL-terminated); false when there is none.
inline bool commandLine(char* buffer, size_t capacity) {
    uint32_t args[2] = {reinterpret_cast<uint32_t>(buffer), capacity};
    return call(kGetCmdline, args) == 0;
}

}  // namespace imu::fw::qemu::semihosting
