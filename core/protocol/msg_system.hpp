#pragma once
// System messages: HEARTBEAT, SYS_STATUS, STATUSTEXT, TIMESYNC, NAMED_VALUE_INT (common.xml).
// Field lists are in wire order; CRC_EXTRA and the payload lengths are derived from them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <tuple>

#include "protocol/enums.hpp"
#include "protocol/field.hpp"

namespace imu::mavlink::msg {

// Presence and state of a system; sent at 1 Hz.
struct Heartbeat {
    static constexpr std::uint32_t id = 0;
    static constexpr std::string_view name = "HEARTBEAT";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::uint32_t customMode = 0;
    std::uint8_t type = 0;          // MAV_TYPE
    std::uint8_t autopilot = 0;     // MAV_AUTOPILOT
    std::uint8_t baseMode = 0;      // MAV_MODE_FLAG bits
    std::uint8_t systemStatus = 0;  // MAV_STATE
    std::uint8_t mavlinkVersion = kMavlinkVersion;

    static constexpr auto fields() {
        return std::tuple{field("custom_mode", &Heartbeat::customMode),
                          field("type", &Heartbeat::type),
                          field("autopilot", &Heartbeat::autopilot),
                          field("base_mode", &Heartbeat::baseMode),
                          field("system_status", &Heartbeat::systemStatus),
                          field("mavlink_version", &Heartbeat::mavlinkVersion)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr Heartbeat decode(std::span<const std::uint8_t> in) {
        return decodeFields<Heartbeat>(in);
    }
};
inline constexpr std::uint8_t Heartbeat::crcExtra = deriveCrcExtra<Heartbeat>();
inline constexpr std::uint8_t Heartbeat::minLength = derivePayloadLength<Heartbeat>(false);
inline constexpr std::uint8_t Heartbeat::maxLength = derivePayloadLength<Heartbeat>(true);

// Sensor presence/health bits (MAV_SYS_STATUS_SENSOR) and link/battery figures.
struct SysStatus {
    static constexpr std::uint32_t id = 1;
    static constexpr std::string_view name = "SYS_STATUS";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::uint32_t onboardControlSensorsPresent = 0;
    std::uint32_t onboardControlSensorsEnabled = 0;
    std::uint32_t onboardControlSensorsHealth = 0;
    std::uint16_t load = 0;            // d%
    std::uint16_t voltageBattery = 0;  // mV
    std::int16_t currentBattery = 0;   // cA
    std::uint16_t dropRateComm = 0;    // c%
    std::uint16_t errorsComm = 0;
    std::uint16_t errorsCount1 = 0;
    std::uint16_t errorsCount2 = 0;
    std::uint16_t errorsCount3 = 0;
    std::uint16_t errorsCount4 = 0;
    std::int8_t batteryRemaining = 0;                        // %
    std::uint32_t onboardControlSensorsPresentExtended = 0;  // extension
    std::uint32_t onboardControlSensorsEnabledExtended = 0;  // extension
    std::uint32_t onboardControlSensorsHealthExtended = 0;   // extension

    static constexpr auto fields() {
        return std::tuple{
            field("onboard_control_sensors_present", &SysStatus::onboardControlSensorsPresent),
            field("onboard_control_sensors_enabled", &SysStatus::onboardControlSensorsEnabled),
            field("onboard_control_sensors_health", &SysStatus::onboardControlSensorsHealth),
            field("load", &SysStatus::load, "d%"),
            field("voltage_battery", &SysStatus::voltageBattery, "mV"),
            field("current_battery", &SysStatus::currentBattery, "cA"),
            field("drop_rate_comm", &SysStatus::dropRateComm, "c%"),
            field("errors_comm", &SysStatus::errorsComm),
            field("errors_count1", &SysStatus::errorsCount1),
            field("errors_count2", &SysStatus::errorsCount2),
            field("errors_count3", &SysStatus::errorsCount3),
            field("errors_count4", &SysStatus::errorsCount4),
            field("battery_remaining", &SysStatus::batteryRemaining, "%"),
            extensionField("onboard_control_sensors_present_extended",
                           &SysStatus::onboardControlSensorsPresentExtended),
            extensionField("onboard_control_sensors_enabled_extended",
                           &SysStatus::onboardControlSensorsEnabledExtended),
            extensionField("onboard_control_sensors_health_extended",
                           &SysStatus::onboardControlSensorsHealthExtended)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr SysStatus decode(std::span<const std::uint8_t> in) {
        return decodeFields<SysStatus>(in);
    }
};
inline constexpr std::uint8_t SysStatus::crcExtra = deriveCrcExtra<SysStatus>();
inline constexpr std::uint8_t SysStatus::minLength = derivePayloadLength<SysStatus>(false);
inline constexpr std::uint8_t SysStatus::maxLength = derivePayloadLength<SysStatus>(true);

// A named integer for debugging and measurements (the firmware's EKF_INSN, CYC_INSN); `name` is
// not NUL-terminated when all 10 chars are used.
struct NamedValueInt {
    static constexpr std::uint32_t id = 252;
    static constexpr std::string_view name = "NAMED_VALUE_INT";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::uint32_t timeBootMs = 0;  // ms
    std::int32_t value = 0;
    std::array<char, 10> valueName{};

    static constexpr auto fields() {
        return std::tuple{field("time_boot_ms", &NamedValueInt::timeBootMs, "ms"),
                          field("value", &NamedValueInt::value),
                          field("name", &NamedValueInt::valueName)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr NamedValueInt decode(std::span<const std::uint8_t> in) {
        return decodeFields<NamedValueInt>(in);
    }
};
inline constexpr std::uint8_t NamedValueInt::crcExtra = deriveCrcExtra<NamedValueInt>();
inline constexpr std::uint8_t NamedValueInt::minLength = derivePayloadLength<NamedValueInt>(false);
inline constexpr std::uint8_t NamedValueInt::maxLength = derivePayloadLength<NamedValueInt>(true);
static_assert(NamedValueInt::crcExtra == 44 && NamedValueInt::maxLength == 18);

// Human-readable event text; `text` is not NUL-terminated when all 50 chars are used.
struct Statustext {
    static constexpr std::uint32_t id = 253;
    static constexpr std::string_view name = "STATUSTEXT";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::uint8_t severity = 0;  // MAV_SEVERITY
    std::array<char, 50> text{};
    std::uint16_t textId = 0;   // groups chunks of one long text, extension
    std::uint8_t chunkSeq = 0;  // extension

    static constexpr auto fields() {
        return std::tuple{field("severity", &Statustext::severity),
                          field("text", &Statustext::text),
                          extensionField("id", &Statustext::textId),
                          extensionField("chunk_seq", &Statustext::chunkSeq)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr Statustext decode(std::span<const std::uint8_t> in) {
        return decodeFields<Statustext>(in);
    }
};
inline constexpr std::uint8_t Statustext::crcExtra = deriveCrcExtra<Statustext>();
inline constexpr std::uint8_t Statustext::minLength = derivePayloadLength<Statustext>(false);
inline constexpr std::uint8_t Statustext::maxLength = derivePayloadLength<Statustext>(true);

// Clock offset estimation: tc1 = 0 in a request, the responder fills it.
struct Timesync {
    static constexpr std::uint32_t id = 111;
    static constexpr std::string_view name = "TIMESYNC";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::int64_t tc1 = 0;              // ns
    std::int64_t ts1 = 0;              // ns
    std::uint8_t targetSystem = 0;     // extension
    std::uint8_t targetComponent = 0;  // extension

    static constexpr auto fields() {
        return std::tuple{field("tc1", &Timesync::tc1, "ns"), field("ts1", &Timesync::ts1, "ns"),
                          extensionField("target_system", &Timesync::targetSystem),
                          extensionField("target_component", &Timesync::targetComponent)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr Timesync decode(std::span<const std::uint8_t> in) {
        return decodeFields<Timesync>(in);
    }
};
inline constexpr std::uint8_t Timesync::crcExtra = deriveCrcExtra<Timesync>();
inline constexpr std::uint8_t Timesync::minLength = derivePayloadLength<Timesync>(false);
inline constexpr std::uint8_t Timesync::maxLength = derivePayloadLength<Timesync>(true);

}  // namespace imu::mavlink::msg
