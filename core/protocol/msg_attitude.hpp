#pragma once
// Attitude messages (common.xml): Euler angles and quaternion, body frame FRD in NED.
// Field lists are in wire order; CRC_EXTRA and the payload lengths are derived from them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <tuple>

#include "protocol/field.hpp"

namespace imu::mavlink::msg {

// Aerospace Z-Y-X Euler angles and body rates.
struct Attitude {
    static constexpr std::uint32_t id = 30;
    static constexpr std::string_view name = "ATTITUDE";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::uint32_t timeBootMs = 0;  // ms
    float roll = 0;                // rad
    float pitch = 0;               // rad
    float yaw = 0;                 // rad
    float rollspeed = 0;           // rad/s
    float pitchspeed = 0;          // rad/s
    float yawspeed = 0;            // rad/s

    static constexpr auto fields() {
        return std::tuple{field("time_boot_ms", &Attitude::timeBootMs, "ms"),
                          field("roll", &Attitude::roll, "rad"),
                          field("pitch", &Attitude::pitch, "rad"),
                          field("yaw", &Attitude::yaw, "rad"),
                          field("rollspeed", &Attitude::rollspeed, "rad/s"),
                          field("pitchspeed", &Attitude::pitchspeed, "rad/s"),
                          field("yawspeed", &Attitude::yawspeed, "rad/s")};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr Attitude decode(std::span<const std::uint8_t> in) {
        return decodeFields<Attitude>(in);
    }
};
inline constexpr std::uint8_t Attitude::crcExtra = deriveCrcExtra<Attitude>();
inline constexpr std::uint8_t Attitude::minLength = derivePayloadLength<Attitude>(false);
inline constexpr std::uint8_t Attitude::maxLength = derivePayloadLength<Attitude>(true);

// Attitude quaternion (q1 = w, Hamilton, body to NED) and body rates.
struct AttitudeQuaternion {
    static constexpr std::uint32_t id = 31;
    static constexpr std::string_view name = "ATTITUDE_QUATERNION";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::uint32_t timeBootMs = 0;        // ms
    float q1 = 0;                        // w
    float q2 = 0;                        // x
    float q3 = 0;                        // y
    float q4 = 0;                        // z
    float rollspeed = 0;                 // rad/s
    float pitchspeed = 0;                // rad/s
    float yawspeed = 0;                  // rad/s
    std::array<float, 4> reprOffsetQ{};  // extension

    static constexpr auto fields() {
        return std::tuple{field("time_boot_ms", &AttitudeQuaternion::timeBootMs, "ms"),
                          field("q1", &AttitudeQuaternion::q1),
                          field("q2", &AttitudeQuaternion::q2),
                          field("q3", &AttitudeQuaternion::q3),
                          field("q4", &AttitudeQuaternion::q4),
                          field("rollspeed", &AttitudeQuaternion::rollspeed, "rad/s"),
                          field("pitchspeed", &AttitudeQuaternion::pitchspeed, "rad/s"),
                          field("yawspeed", &AttitudeQuaternion::yawspeed, "rad/s"),
                          extensionField("repr_offset_q", &AttitudeQuaternion::reprOffsetQ)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr AttitudeQuaternion decode(std::span<const std::uint8_t> in) {
        return decodeFields<AttitudeQuaternion>(in);
    }
};
inline constexpr std::uint8_t AttitudeQuaternion::crcExtra = deriveCrcExtra<AttitudeQuaternion>();
inline constexpr std::uint8_t AttitudeQuaternion::minLength =
    derivePayloadLength<AttitudeQuaternion>(false);
inline constexpr std::uint8_t AttitudeQuaternion::maxLength =
    derivePayloadLength<AttitudeQuaternion>(true);

}  // namespace imu::mavlink::msg
