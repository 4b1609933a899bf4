#pragma once
// Command protocol messages (common.xml): MAV_CMD ids are in enums.hpp.
// Field lists are in wire order; CRC_EXTRA and the payload lengths are derived from them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <tuple>

#include "protocol/field.hpp"

namespace imu::mavlink::msg {

// A command with seven float parameters; answered by COMMAND_ACK.
struct CommandLong {
    static constexpr std::uint32_t id = 76;
    static constexpr std::string_view name = "COMMAND_LONG";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    float param1 = 0;
    float param2 = 0;
    float param3 = 0;
    float param4 = 0;
    float param5 = 0;
    float param6 = 0;
    float param7 = 0;
    std::uint16_t command = 0;  // MAV_CMD
    std::uint8_t targetSystem = 0;
    std::uint8_t targetComponent = 0;
    std::uint8_t confirmation = 0;

    static constexpr auto fields() {
        return std::tuple{field("param1", &CommandLong::param1),
                          field("param2", &CommandLong::param2),
                          field("param3", &CommandLong::param3),
                          field("param4", &CommandLong::param4),
                          field("param5", &CommandLong::param5),
                          field("param6", &CommandLong::param6),
                          field("param7", &CommandLong::param7),
                          field("command", &CommandLong::command),
                          field("target_system", &CommandLong::targetSystem),
                          field("target_component", &CommandLong::targetComponent),
                          field("confirmation", &CommandLong::confirmation)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr CommandLong decode(std::span<const std::uint8_t> in) {
        return decodeFields<CommandLong>(in);
    }
};
inline constexpr std::uint8_t CommandLong::crcExtra = deriveCrcExtra<CommandLong>();
inline constexpr std::uint8_t CommandLong::minLength = derivePayloadLength<CommandLong>(false);
inline constexpr std::uint8_t CommandLong::maxLength = derivePayloadLength<CommandLong>(true);

// Result of a command.
struct CommandAck {
    static constexpr std::uint32_t id = 77;
    static constexpr std::string_view name = "COMMAND_ACK";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::uint16_t command = 0;         // MAV_CMD
    std::uint8_t result = 0;           // MAV_RESULT
    std::uint8_t progress = 0;         // %, extension
    std::int32_t resultParam2 = 0;     // extension
    std::uint8_t targetSystem = 0;     // extension
    std::uint8_t targetComponent = 0;  // extension

    static constexpr auto fields() {
        return std::tuple{field("command", &CommandAck::command),
                          field("result", &CommandAck::result),
                          extensionField("progress", &CommandAck::progress, "%"),
                          extensionField("result_param2", &CommandAck::resultParam2),
                          extensionField("target_system", &CommandAck::targetSystem),
                          extensionField("target_component", &CommandAck::targetComponent)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr CommandAck decode(std::span<const std::uint8_t> in) {
        return decodeFields<CommandAck>(in);
    }
};
inline constexpr std::uint8_t CommandAck::crcExtra = deriveCrcExtra<CommandAck>();
inline constexpr std::uint8_t CommandAck::minLength = derivePayloadLength<CommandAck>(false);
inline constexpr std::uint8_t CommandAck::maxLength = derivePayloadLength<CommandAck>(true);

}  // namespace imu::mavlink::msg
