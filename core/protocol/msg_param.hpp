#pragma once
// Parameter protocol messages (common.xml). param_id is 16 chars, NUL-terminated only when shorter.
// Field lists are in wire order; CRC_EXTRA and the payload lengths are derived from them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <tuple>

#include "protocol/field.hpp"

namespace imu::mavlink::msg {

// Read one parameter by name (param_index -1) or by index.
struct ParamRequestRead {
    static constexpr std::uint32_t id = 20;
    static constexpr std::string_view name = "PARAM_REQUEST_READ";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::int16_t paramIndex = 0;
    std::uint8_t targetSystem = 0;
    std::uint8_t targetComponent = 0;
    std::array<char, 16> paramId{};

    static constexpr auto fields() {
        return std::tuple{field("param_index", &ParamRequestRead::paramIndex),
                          field("target_system", &ParamRequestRead::targetSystem),
                          field("target_component", &ParamRequestRead::targetComponent),
                          field("param_id", &ParamRequestRead::paramId)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr ParamRequestRead decode(std::span<const std::uint8_t> in) {
        return decodeFields<ParamRequestRead>(in);
    }
};
inline constexpr std::uint8_t ParamRequestRead::crcExtra = deriveCrcExtra<ParamRequestRead>();
inline constexpr std::uint8_t ParamRequestRead::minLength =
    derivePayloadLength<ParamRequestRead>(false);
inline constexpr std::uint8_t ParamRequestRead::maxLength =
    derivePayloadLength<ParamRequestRead>(true);

// Request every parameter; answered by a PARAM_VALUE per parameter.
struct ParamRequestList {
    static constexpr std::uint32_t id = 21;
    static constexpr std::string_view name = "PARAM_REQUEST_LIST";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::uint8_t targetSystem = 0;
    std::uint8_t targetComponent = 0;

    static constexpr auto fields() {
        return std::tuple{field("target_system", &ParamRequestList::targetSystem),
                          field("target_component", &ParamRequestList::targetComponent)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr ParamRequestList decode(std::span<const std::uint8_t> in) {
        return decodeFields<ParamRequestList>(in);
    }
};
inline constexpr std::uint8_t ParamRequestList::crcExtra = deriveCrcExtra<ParamRequestList>();
inline constexpr std::uint8_t ParamRequestList::minLength =
    derivePayloadLength<ParamRequestList>(false);
inline constexpr std::uint8_t ParamRequestList::maxLength =
    derivePayloadLength<ParamRequestList>(true);

// One parameter value with its index and the total count.
struct ParamValue {
    static constexpr std::uint32_t id = 22;
    static constexpr std::string_view name = "PARAM_VALUE";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    float paramValue = 0;
    std::uint16_t paramCount = 0;
    std::uint16_t paramIndex = 0;
    std::array<char, 16> paramId{};
    std::uint8_t paramType = 0;  // MAV_PARAM_TYPE

    static constexpr auto fields() {
        return std::tuple{field("param_value", &ParamValue::paramValue),
                          field("param_count", &ParamValue::paramCount),
                          field("param_index", &ParamValue::paramIndex),
                          field("param_id", &ParamValue::paramId),
                          field("param_type", &ParamValue::paramType)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr ParamValue decode(std::span<const std::uint8_t> in) {
        return decodeFields<ParamValue>(in);
    }
};
inline constexpr std::uint8_t ParamValue::crcExtra = deriveCrcExtra<ParamValue>();
inline constexpr std::uint8_t ParamValue::minLength = derivePayloadLength<ParamValue>(false);
inline constexpr std::uint8_t ParamValue::maxLength = derivePayloadLength<ParamValue>(true);

// Write one parameter; answered by PARAM_VALUE with the value in force.
struct ParamSet {
    static constexpr std::uint32_t id = 23;
    static constexpr std::string_view name = "PARAM_SET";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    float paramValue = 0;
    std::uint8_t targetSystem = 0;
    std::uint8_t targetComponent = 0;
    std::array<char, 16> paramId{};
    std::uint8_t paramType = 0;  // MAV_PARAM_TYPE

    static constexpr auto fields() {
        return std::tuple{field("param_value", &ParamSet::paramValue),
                          field("target_system", &ParamSet::targetSystem),
                          field("target_component", &ParamSet::targetComponent),
                          field("param_id", &ParamSet::paramId),
                          field("param_type", &ParamSet::paramType)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr ParamSet decode(std::span<const std::uint8_t> in) {
        return decodeFields<ParamSet>(in);
    }
};
inline constexpr std::uint8_t ParamSet::crcExtra = deriveCrcExtra<ParamSet>();
inline constexpr std::uint8_t ParamSet::minLength = derivePayloadLength<ParamSet>(false);
inline constexpr std::uint8_t ParamSet::maxLength = derivePayloadLength<ParamSet>(true);

}  // namespace imu::mavlink::msg
