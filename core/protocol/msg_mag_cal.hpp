#pragma once
// Magnetometer calibration messages (ardupilotmega.xml).
// Field lists are in wire order; CRC_EXTRA and the payload lengths are derived from them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <tuple>

#include "protocol/field.hpp"

namespace imu::mavlink::msg {

// Progress of an onboard compass calibration.
struct MagCalProgress {
    static constexpr std::uint32_t id = 191;
    static constexpr std::string_view name = "MAG_CAL_PROGRESS";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    float directionX = 0;
    float directionY = 0;
    float directionZ = 0;
    std::uint8_t compassId = 0;
    std::uint8_t calMask = 0;
    std::uint8_t calStatus = 0;  // MAG_CAL_STATUS
    std::uint8_t attempt = 0;
    std::uint8_t completionPct = 0;                 // %
    std::array<std::uint8_t, 10> completionMask{};  // bitmask of sphere sections seen

    static constexpr auto fields() {
        return std::tuple{field("direction_x", &MagCalProgress::directionX),
                          field("direction_y", &MagCalProgress::directionY),
                          field("direction_z", &MagCalProgress::directionZ),
                          field("compass_id", &MagCalProgress::compassId),
                          field("cal_mask", &MagCalProgress::calMask),
                          field("cal_status", &MagCalProgress::calStatus),
                          field("attempt", &MagCalProgress::attempt),
                          field("completion_pct", &MagCalProgress::completionPct, "%"),
                          field("completion_mask", &MagCalProgress::completionMask)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr MagCalProgress decode(std::span<const std::uint8_t> in) {
        return decodeFields<MagCalProgress>(in);
    }
};
inline constexpr std::uint8_t MagCalProgress::crcExtra = deriveCrcExtra<MagCalProgress>();
inline constexpr std::uint8_t MagCalProgress::minLength =
    derivePayloadLength<MagCalProgress>(false);
inline constexpr std::uint8_t MagCalProgress::maxLength = derivePayloadLength<MagCalProgress>(true);

// Result of an onboard compass calibration.
struct MagCalReport {
    static constexpr std::uint32_t id = 192;
    static constexpr std::string_view name = "MAG_CAL_REPORT";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    float fitness = 0;  // mgauss, RMS residual
    float ofsX = 0;     // mgauss
    float ofsY = 0;     // mgauss
    float ofsZ = 0;     // mgauss
    float diagX = 0;
    float diagY = 0;
    float diagZ = 0;
    float offdiagX = 0;
    float offdiagY = 0;
    float offdiagZ = 0;
    std::uint8_t compassId = 0;
    std::uint8_t calMask = 0;
    std::uint8_t calStatus = 0;  // MAG_CAL_STATUS
    std::uint8_t autosaved = 0;
    float orientationConfidence = 0;  // extension
    std::uint8_t oldOrientation = 0;  // extension
    std::uint8_t newOrientation = 0;  // extension
    float scaleFactor = 0;            // extension

    static constexpr auto fields() {
        return std::tuple{
            field("fitness", &MagCalReport::fitness, "mgauss"),
            field("ofs_x", &MagCalReport::ofsX, "mgauss"),
            field("ofs_y", &MagCalReport::ofsY, "mgauss"),
            field("ofs_z", &MagCalReport::ofsZ, "mgauss"),
            field("diag_x", &MagCalReport::diagX),
            field("diag_y", &MagCalReport::diagY),
            field("diag_z", &MagCalReport::diagZ),
            field("offdiag_x", &MagCalReport::offdiagX),
            field("offdiag_y", &MagCalReport::offdiagY),
            field("offdiag_z", &MagCalReport::offdiagZ),
            field("compass_id", &MagCalReport::compassId),
            field("cal_mask", &MagCalReport::calMask),
            field("cal_status", &MagCalReport::calStatus),
            field("autosaved", &MagCalReport::autosaved),
            extensionField("orientation_confidence", &MagCalReport::orientationConfidence),
            extensionField("old_orientation", &MagCalReport::oldOrientation),
            extensionField("new_orientation", &MagCalReport::newOrientation),
            extensionField("scale_factor", &MagCalReport::scaleFactor)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr MagCalReport decode(std::span<const std::uint8_t> in) {
        return decodeFields<MagCalReport>(in);
    }
};
inline constexpr std::uint8_t MagCalReport::crcExtra = deriveCrcExtra<MagCalReport>();
inline constexpr std::uint8_t MagCalReport::minLength = derivePayloadLength<MagCalReport>(false);
inline constexpr std::uint8_t MagCalReport::maxLength = derivePayloadLength<MagCalReport>(true);

}  // namespace imu::mavlink::msg
