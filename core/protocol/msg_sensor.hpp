#pragma once
// Sensor messages (common.xml): GPS_RAW_INT, SCALED_IMU, RAW_IMU, HIGHRES_IMU.
// Field lists are in wire order; CRC_EXTRA and the payload lengths are derived from them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <tuple>

#include "protocol/field.hpp"

namespace imu::mavlink::msg {

// GPS fix as reported by the receiver (not the fused position).
struct GpsRawInt {
    static constexpr std::uint32_t id = 24;
    static constexpr std::string_view name = "GPS_RAW_INT";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::uint64_t timeUsec = 0;  // us
    std::int32_t lat = 0;        // degE7
    std::int32_t lon = 0;        // degE7
    std::int32_t alt = 0;        // mm, MSL
    std::uint16_t eph = 0;       // HDOP * 100, UINT16_MAX unknown
    std::uint16_t epv = 0;       // VDOP * 100, UINT16_MAX unknown
    std::uint16_t vel = 0;       // cm/s
    std::uint16_t cog = 0;       // cdeg
    std::uint8_t fixType = 0;    // GPS_FIX_TYPE
    std::uint8_t satellitesVisible = 0;
    std::int32_t altEllipsoid = 0;  // mm, extension
    std::uint32_t hAcc = 0;         // mm, extension
    std::uint32_t vAcc = 0;         // mm, extension
    std::uint32_t velAcc = 0;       // mm/s, extension
    std::uint32_t hdgAcc = 0;       // degE5, extension
    std::uint16_t yaw = 0;          // cdeg, extension

    static constexpr auto fields() {
        return std::tuple{field("time_usec", &GpsRawInt::timeUsec, "us"),
                          field("lat", &GpsRawInt::lat, "degE7"),
                          field("lon", &GpsRawInt::lon, "degE7"),
                          field("alt", &GpsRawInt::alt, "mm"),
                          field("eph", &GpsRawInt::eph),
                          field("epv", &GpsRawInt::epv),
                          field("vel", &GpsRawInt::vel, "cm/s"),
                          field("cog", &GpsRawInt::cog, "cdeg"),
                          field("fix_type", &GpsRawInt::fixType),
                          field("satellites_visible", &GpsRawInt::satellitesVisible),
                          extensionField("alt_ellipsoid", &GpsRawInt::altEllipsoid, "mm"),
                          extensionField("h_acc", &GpsRawInt::hAcc, "mm"),
                          extensionField("v_acc", &GpsRawInt::vAcc, "mm"),
                          extensionField("vel_acc", &GpsRawInt::velAcc, "mm/s"),
                          extensionField("hdg_acc", &GpsRawInt::hdgAcc, "degE5"),
                          extensionField("yaw", &GpsRawInt::yaw, "cdeg")};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr GpsRawInt decode(std::span<const std::uint8_t> in) {
        return decodeFields<GpsRawInt>(in);
    }
};
inline constexpr std::uint8_t GpsRawInt::crcExtra = deriveCrcExtra<GpsRawInt>();
inline constexpr std::uint8_t GpsRawInt::minLength = derivePayloadLength<GpsRawInt>(false);
inline constexpr std::uint8_t GpsRawInt::maxLength = derivePayloadLength<GpsRawInt>(true);

// Calibrated IMU readings in physical units (body frame FRD).
struct ScaledImu {
    static constexpr std::uint32_t id = 26;
    static constexpr std::string_view name = "SCALED_IMU";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::uint32_t timeBootMs = 0;  // ms
    std::int16_t xacc = 0;         // mG
    std::int16_t yacc = 0;         // mG
    std::int16_t zacc = 0;         // mG
    std::int16_t xgyro = 0;        // mrad/s
    std::int16_t ygyro = 0;        // mrad/s
    std::int16_t zgyro = 0;        // mrad/s
    std::int16_t xmag = 0;         // mgauss
    std::int16_t ymag = 0;         // mgauss
    std::int16_t zmag = 0;         // mgauss
    std::int16_t temperature = 0;  // cdegC, extension

    static constexpr auto fields() {
        return std::tuple{field("time_boot_ms", &ScaledImu::timeBootMs, "ms"),
                          field("xacc", &ScaledImu::xacc, "mG"),
                          field("yacc", &ScaledImu::yacc, "mG"),
                          field("zacc", &ScaledImu::zacc, "mG"),
                          field("xgyro", &ScaledImu::xgyro, "mrad/s"),
                          field("ygyro", &ScaledImu::ygyro, "mrad/s"),
                          field("zgyro", &ScaledImu::zgyro, "mrad/s"),
                          field("xmag", &ScaledImu::xmag, "mgauss"),
                          field("ymag", &ScaledImu::ymag, "mgauss"),
                          field("zmag", &ScaledImu::zmag, "mgauss"),
                          extensionField("temperature", &ScaledImu::temperature, "cdegC")};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr ScaledImu decode(std::span<const std::uint8_t> in) {
        return decodeFields<ScaledImu>(in);
    }
};
inline constexpr std::uint8_t ScaledImu::crcExtra = deriveCrcExtra<ScaledImu>();
inline constexpr std::uint8_t ScaledImu::minLength = derivePayloadLength<ScaledImu>(false);
inline constexpr std::uint8_t ScaledImu::maxLength = derivePayloadLength<ScaledImu>(true);

// Raw, uncalibrated sensor counts (the calibration wizard uses them).
struct RawImu {
    static constexpr std::uint32_t id = 27;
    static constexpr std::string_view name = "RAW_IMU";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::uint64_t timeUsec = 0;  // us
    std::int16_t xacc = 0;
    std::int16_t yacc = 0;
    std::int16_t zacc = 0;
    std::int16_t xgyro = 0;
    std::int16_t ygyro = 0;
    std::int16_t zgyro = 0;
    std::int16_t xmag = 0;
    std::int16_t ymag = 0;
    std::int16_t zmag = 0;
    std::uint8_t sensorId = 0;     // IMU instance, extension
    std::int16_t temperature = 0;  // cdegC, extension

    static constexpr auto fields() {
        return std::tuple{field("time_usec", &RawImu::timeUsec, "us"),
                          field("xacc", &RawImu::xacc),
                          field("yacc", &RawImu::yacc),
                          field("zacc", &RawImu::zacc),
                          field("xgyro", &RawImu::xgyro),
                          field("ygyro", &RawImu::ygyro),
                          field("zgyro", &RawImu::zgyro),
                          field("xmag", &RawImu::xmag),
                          field("ymag", &RawImu::ymag),
                          field("zmag", &RawImu::zmag),
                          extensionField("id", &RawImu::sensorId),
                          extensionField("temperature", &RawImu::temperature, "cdegC")};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr RawImu decode(std::span<const std::uint8_t> in) {
        return decodeFields<RawImu>(in);
    }
};
inline constexpr std::uint8_t RawImu::crcExtra = deriveCrcExtra<RawImu>();
inline constexpr std::uint8_t RawImu::minLength = derivePayloadLength<RawImu>(false);
inline constexpr std::uint8_t RawImu::maxLength = derivePayloadLength<RawImu>(true);

// IMU readings in SI-like units, float precision.
struct HighresImu {
    static constexpr std::uint32_t id = 105;
    static constexpr std::string_view name = "HIGHRES_IMU";
    static const std::uint8_t crcExtra;
    static const std::uint8_t minLength;  // payload bytes without extensions
    static const std::uint8_t maxLength;  // payload bytes with extensions

    std::uint64_t timeUsec = 0;       // us
    float xacc = 0;                   // m/s/s
    float yacc = 0;                   // m/s/s
    float zacc = 0;                   // m/s/s
    float xgyro = 0;                  // rad/s
    float ygyro = 0;                  // rad/s
    float zgyro = 0;                  // rad/s
    float xmag = 0;                   // gauss
    float ymag = 0;                   // gauss
    float zmag = 0;                   // gauss
    float absPressure = 0;            // hPa
    float diffPressure = 0;           // hPa
    float pressureAlt = 0;            // m
    float temperature = 0;            // degC
    std::uint16_t fieldsUpdated = 0;  // HIGHRES_IMU_UPDATED_FLAGS
    std::uint8_t sensorId = 0;        // IMU instance, extension

    static constexpr auto fields() {
        return std::tuple{field("time_usec", &HighresImu::timeUsec, "us"),
                          field("xacc", &HighresImu::xacc, "m/s/s"),
                          field("yacc", &HighresImu::yacc, "m/s/s"),
                          field("zacc", &HighresImu::zacc, "m/s/s"),
                          field("xgyro", &HighresImu::xgyro, "rad/s"),
                          field("ygyro", &HighresImu::ygyro, "rad/s"),
                          field("zgyro", &HighresImu::zgyro, "rad/s"),
                          field("xmag", &HighresImu::xmag, "gauss"),
                          field("ymag", &HighresImu::ymag, "gauss"),
                          field("zmag", &HighresImu::zmag, "gauss"),
                          field("abs_pressure", &HighresImu::absPressure, "hPa"),
                          field("diff_pressure", &HighresImu::diffPressure, "hPa"),
                          field("pressure_alt", &HighresImu::pressureAlt, "m"),
                          field("temperature", &HighresImu::temperature, "degC"),
                          field("fields_updated", &HighresImu::fieldsUpdated),
                          extensionField("id", &HighresImu::sensorId)};
    }
    constexpr std::size_t encode(std::span<std::uint8_t> out) const {
        return encodeFields(*this, out);
    }
    static constexpr HighresImu decode(std::span<const std::uint8_t> in) {
        return decodeFields<HighresImu>(in);
    }
};
inline constexpr std::uint8_t HighresImu::crcExtra = deriveCrcExtra<HighresImu>();
inline constexpr std::uint8_t HighresImu::minLength = derivePayloadLength<HighresImu>(false);
inline constexpr std::uint8_t HighresImu::maxLength = derivePayloadLength<HighresImu>(true);

}  // namespace imu::mavlink::msg
