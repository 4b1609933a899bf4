#pragma once
// Little-endian scalar serialisation, written with shifts so it is independent of the host's
// byte order. Reads past the end of the input yield zero: a truncated payload decodes as if it
// had been zero-filled, and no input can make a decoder read out of bounds.
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>

namespace imu::mavlink::wire {

// The MAVLink XML type name of each C++ field type (used for CRC_EXTRA).
template <typename T>
struct TypeName;
template <>
struct TypeName<char> {
    static constexpr std::string_view value = "char";
};
template <>
struct TypeName<std::uint8_t> {
    static constexpr std::string_view value = "uint8_t";
};
template <>
struct TypeName<std::int8_t> {
    static constexpr std::string_view value = "int8_t";
};
template <>
struct TypeName<std::uint16_t> {
    static constexpr std::string_view value = "uint16_t";
};
template <>
struct TypeName<std::int16_t> {
    static constexpr std::string_view value = "int16_t";
};
template <>
struct TypeName<std::uint32_t> {
    static constexpr std::string_view value = "uint32_t";
};
template <>
struct TypeName<std::int32_t> {
    static constexpr std::string_view value = "int32_t";
};
template <>
struct TypeName<std::uint64_t> {
    static constexpr std::string_view value = "uint64_t";
};
template <>
struct TypeName<std::int64_t> {
    static constexpr std::string_view value = "int64_t";
};
template <>
struct TypeName<float> {
    static constexpr std::string_view value = "float";
};
template <>
struct TypeName<double> {
    static constexpr std::string_view value = "double";
};

// Scalars have length 0; std::array<T, N> fields are MAVLink arrays of N elements of T.
template <typename T>
struct ArrayTraits {
    using Element = T;
    static constexpr std::size_t length = 0;
};
template <typename T, std::size_t N>
struct ArrayTraits<std::array<T, N>> {
    using Element = T;
    static constexpr std::size_t length = N;
};

template <typename T>
using UnsignedOfSize = std::conditional_t<
    sizeof(T) == 1, std::uint8_t,
    std::conditional_t<sizeof(T) == 2, std::uint16_t,
                       std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;

template <typename T>
constexpr void put(std::span<std::uint8_t> out, std::size_t offset, T value) {
    using U = UnsignedOfSize<T>;
    const U bits = std::bit_cast<U>(value);
    for (std::size_t i = 0; i < sizeof(T) && offset + i < out.size(); ++i) {
        out[offset + i] = static_cast<std::uint8_t>(bits >> (8 * i));
    }
}

template <typename T>
constexpr T get(std::span<const std::uint8_t> in, std::size_t offset) {
    using U = UnsignedOfSize<T>;
    U bits = 0;
    for (std::size_t i = 0; i < sizeof(T) && offset + i < in.size(); ++i) {
        bits = static_cast<U>(bits | static_cast<U>(static_cast<U>(in[offset + i]) << (8 * i)));
    }
    return std::bit_cast<T>(bits);
}

}  // namespace imu::mavlink::wire
