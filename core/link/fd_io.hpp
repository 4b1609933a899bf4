#pragma once
// poll()-based reads and writes on a non-blocking file descriptor, shared by the fd-backed links.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace imu::link {

// Result of one fd operation: count >= 0 on success; failed with `error` set when the peer or
// device is gone (hang-up, EOF, EIO, reset...).
struct FdResult {
    std::size_t count{0};
    bool failed{false};
    std::string error;
};

FdResult readFd(int fd, std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout);
FdResult writeFd(int fd, std::span<const std::uint8_t> data, std::chrono::milliseconds timeout,
                 bool isSocket);

bool setNonBlocking(int fd, std::string& error);

// strerror() text of errno, with the call that failed: "open /dev/x: No such file or directory".
std::string errnoText(const std::string& what);

}  // namespace imu::link
