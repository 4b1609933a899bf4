#pragma once
// Helpers for the protocol tests: hex strings, random messages, framing into a byte stream.
#include <array>
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "protocol/mavlink.hpp"

namespace imu::mavlink::test {

inline std::string toHex(std::span<const std::uint8_t> bytes) {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string s;
    for (std::uint8_t b : bytes) {
        s += kDigits[b >> 4];
        s += kDigits[b & 0xF];
    }
    return s;
}

template <typename T>
void randomize(T& value, std::mt19937& rng) {
    if constexpr (std::is_floating_point_v<T>) {
        value = static_cast<T>(std::uniform_real_distribution<double>(-1e6, 1e6)(rng));
    } else if constexpr (std::is_same_v<T, char>) {
        value = static_cast<char>(std::uniform_int_distribution<int>(32, 126)(rng));
    } else {
        value = static_cast<T>(rng());
        if constexpr (sizeof(T) == 8) value = static_cast<T>((std::uint64_t{rng()} << 32) | rng());
    }
}

template <typename T, std::size_t N>
void randomize(std::array<T, N>& values, std::mt19937& rng) {
    // char arrays get a random length, full ones included; other arrays every element.
    std::size_t n = N;
    if constexpr (std::is_same_v<T, char>)
        n = std::uniform_int_distribution<std::size_t>(0, N)(rng);
    values = {};
    for (std::size_t i = 0; i < n; ++i) randomize(values[i], rng);
}

template <typename M>
M randomMessage(std::mt19937& rng) {
    M msg{};
    std::apply([&](const auto&... f) { (randomize(msg.*(f.member), rng), ...); }, M::fields());
    return msg;
}

template <typename M>
std::array<std::uint8_t, M::maxLength> payloadOf(const M& msg) {
    std::array<std::uint8_t, M::maxLength> payload{};
    msg.encode(payload);
    return payload;
}

template <typename M>
std::vector<std::uint8_t> frameOf(const M& msg, FrameHeader header = {}) {
    std::array<std::uint8_t, kMaxFrameLength> buffer{};
    const std::size_t n = encodeFrame(msg, header, buffer);
    return {buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n)};
}

struct Collected {
    std::vector<std::vector<std::uint8_t>> verified;
    std::vector<std::vector<std::uint8_t>> unknown;
};

inline Collected feedAll(Parser& parser, std::span<const std::uint8_t> bytes) {
    Collected out;
    parser.feed(bytes, [&](const Frame& f) {
        auto& list = f.verified() ? out.verified : out.unknown;
        list.emplace_back(f.bytes().begin(), f.bytes().end());
    });
    return out;
}

inline void append(std::vector<std::uint8_t>& stream, std::span<const std::uint8_t> bytes) {
    stream.insert(stream.end(), bytes.begin(), bytes.end());
}

}  // namespace imu::mavlink::test
