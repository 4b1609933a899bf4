#pragma once
// A message is described once, by its field list in wire order; everything else is derived from
// it at compile time: CRC_EXTRA, minimum/maximum payload length, encoding, decoding and the
// generic field visitor used by message inspectors.
//
// Wire order (MAVLink serialisation rules): base fields stable-sorted by element size (8, 4, 2, 1
// bytes; arrays by their element type), then extension fields in definition order. The field
// lists below are written in that order; wireOrderIsValid() checks it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "protocol/crc.hpp"
#include "protocol/wire.hpp"

namespace imu::mavlink {

template <typename M, typename T>
struct Field {
    using Message = M;
    using Value = T;
    using Element = typename wire::ArrayTraits<T>::Element;
    static constexpr std::size_t arrayLength = wire::ArrayTraits<T>::length;  // 0: scalar
    static constexpr std::size_t elementSize = sizeof(Element);
    static constexpr std::size_t wireSize = elementSize * (arrayLength == 0 ? 1 : arrayLength);
    static constexpr std::string_view typeName = wire::TypeName<Element>::value;

    std::string_view name;  // the field's name in the MAVLink XML (part of CRC_EXTRA)
    T M::*member;
    std::string_view unit;  // MAVLink unit string, empty if none
    bool extension;
};

template <typename M, typename T>
constexpr Field<M, T> field(std::string_view name, T M::*member, std::string_view unit = {}) {
    return {name, member, unit, false};
}

template <typename M, typename T>
constexpr Field<M, T> extensionField(std::string_view name, T M::*member,
                                     std::string_view unit = {}) {
    return {name, member, unit, true};
}

namespace detail {

// The field list as one constant: encode and decode then use compile-time member pointers
// instead of building the tuple at run time (which costs about 5 KB of code at -Os on the MCU).
template <typename M>
inline constexpr auto kFieldsOf = M::fields();

template <typename M, typename Fn>
constexpr void forEachField(Fn&& fn) {
    std::apply([&](const auto&... f) { (fn(f), ...); }, kFieldsOf<M>);
}

}  // namespace detail

template <typename M>
constexpr bool wireOrderIsValid() {
    bool valid = true;
    bool inExtensions = false;
    std::size_t previousSize = 8;
    detail::forEachField<M>([&](const auto& f) {
        if (f.extension) {
            inExtensions = true;
            return;
        }
        if (inExtensions || f.elementSize > previousSize) valid = false;
        previousSize = f.elementSize;
    });
    return valid;
}

template <typename M>
constexpr std::uint8_t deriveCrcExtra() {
    constexpr std::uint8_t kSpace = ' ';
    static_assert(wireOrderIsValid<M>(), "field list is not in MAVLink wire order");
    std::uint16_t crc = crcAccumulate(M::name, kCrcInit);
    crc = crcAccumulate(kSpace, crc);
    detail::forEachField<M>([&](const auto& f) {
        if (f.extension) return;
        crc = crcAccumulate(f.typeName, crc);
        crc = crcAccumulate(kSpace, crc);
        crc = crcAccumulate(f.name, crc);
        crc = crcAccumulate(kSpace, crc);
        if (f.arrayLength != 0) crc = crcAccumulate(static_cast<std::uint8_t>(f.arrayLength), crc);
    });
    return static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

template <typename M>
constexpr std::uint8_t derivePayloadLength(bool withExtensions) {
    std::size_t length = 0;
    detail::forEachField<M>([&](const auto& f) {
        if (withExtensions || !f.extension) length += f.wireSize;
    });
    return static_cast<std::uint8_t>(length);
}

// Writes every field (extensions included) at its wire offset; returns the bytes written
// (M's maximum payload length), or 0 if `out` is too small.
template <typename M>
constexpr std::size_t encodeFields(const M& msg, std::span<std::uint8_t> out) {
    constexpr std::size_t maxLength = derivePayloadLength<M>(true);
    if (out.size() < maxLength) return 0;
    std::size_t offset = 0;
    detail::forEachField<M>([&](const auto& f) {
        using F = std::remove_cvref_t<decltype(f)>;
        const auto& value = msg.*(f.member);
        if constexpr (F::arrayLength == 0) {
            wire::put(out, offset, value);
        } else {
            for (std::size_t i = 0; i < F::arrayLength; ++i) {
                wire::put(out, offset + i * F::elementSize, value[i]);
            }
        }
        offset += F::wireSize;
    });
    return offset;
}

// Reads every field; bytes missing at the end of `in` read as zero (truncated payloads and
// extensions the sender does not know), bytes beyond the known fields are ignored.
template <typename M>
constexpr M decodeFields(std::span<const std::uint8_t> in) {
    M msg{};
    std::size_t offset = 0;
    detail::forEachField<M>([&](const auto& f) {
        using F = std::remove_cvref_t<decltype(f)>;
        auto& value = msg.*(f.member);
        if constexpr (F::arrayLength == 0) {
            value = wire::get<typename F::Element>(in, offset);
        } else {
            for (std::size_t i = 0; i < F::arrayLength; ++i) {
                value[i] = wire::get<typename F::Element>(in, offset + i * F::elementSize);
            }
        }
        offset += F::wireSize;
    });
    return msg;
}

// One field value as a message inspector shows it. Numeric arrays are visited element by
// element (index >= 0); char arrays are one text value (up to the first NUL, or the whole
// array when it is full). 64-bit integers beyond 2^53 lose precision in `number`; integer
// fields also carry their exact value in `integer` (signed types) or `unsignedInteger`.
struct FieldValue {
    std::string_view name;
    std::string_view unit;
    std::string_view typeName;
    int index = -1;
    bool extension = false;
    bool isText = false;
    double number = 0;
    std::string_view text;
    bool isInteger = false;
    bool isSigned = false;
    std::int64_t integer = 0;
    std::uint64_t unsignedInteger = 0;

    template <typename T>
    constexpr void setNumber(T value) {
        number = static_cast<double>(value);
        if constexpr (std::is_integral_v<T>) {
            isInteger = true;
            isSigned = std::is_signed_v<T>;
            if constexpr (std::is_signed_v<T>)
                integer = value;
            else
                unsignedInteger = value;
        }
    }
};

template <typename M, typename Visitor>
constexpr void visitFields(const M& msg, Visitor&& visitor) {
    detail::forEachField<M>([&](const auto& f) {
        using F = std::remove_cvref_t<decltype(f)>;
        FieldValue v{f.name, f.unit, F::typeName, -1, f.extension, false, 0, {}};
        const auto& value = msg.*(f.member);
        if constexpr (std::is_same_v<typename F::Element, char>) {
            std::size_t n = 0;
            while (n < F::arrayLength && value[n] != '\0') ++n;
            v.isText = true;
            v.text = std::string_view(value.data(), n);
            visitor(v);
        } else if constexpr (F::arrayLength == 0) {
            v.setNumber(value);
            visitor(v);
        } else {
            for (std::size_t i = 0; i < F::arrayLength; ++i) {
                v.index = static_cast<int>(i);
                v.setNumber(value[i]);
                visitor(v);
            }
        }
    });
}

}  // namespace imu::mavlink
