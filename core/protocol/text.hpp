#pragma once
// Fixed-length MAVLink char fields (param_id[16], STATUSTEXT text[50]): NUL-terminated only when
// shorter than the array, so a full array has no terminator.
#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>

namespace imu::mavlink {

template <std::size_t N>
constexpr std::string_view textOf(const std::array<char, N>& chars) {
    std::size_t n = 0;
    while (n < N && chars[n] != '\0') ++n;
    return std::string_view(chars.data(), n);
}

// Copies at most N characters and zero-fills the rest; longer text is cut at N.
template <std::size_t N>
constexpr std::array<char, N> makeText(std::string_view text) {
    std::array<char, N> chars{};
    const std::size_t n = std::min(N, text.size());
    for (std::size_t i = 0; i < n; ++i) chars[i] = text[i];
    return chars;
}

}  // namespace imu::mavlink
