#pragma once
// NMEA 0183 parser for the GPS on COM1, fed one byte at a time. Reads GGA, RMC, GSA, VTG and GSV
// from the GP, GN, GL, GA and GB talkers (NMEA 2.x to 4.10 field counts) into a GpsFix.
// Sentences without a '*hh' checksum are rejected: every u-blox receiver sends one, and a line
// without it is far more likely a fragment than a valid sentence.
#include <cstddef>
#include <cstdint>

#include "gps/nmea_fields.hpp"
#include "math/units.hpp"

namespace imu::fw::gps {

enum class FixType : uint8_t { NoGps = 0, NoFix = 1, Fix2D = 2, Fix3D = 3 };

// The sentence types the parser reads (Other: well-formed, nothing we need: GLL, TXT, ZDA).
enum class SentenceType : uint8_t { None, Gga, Rmc, Gsa, Vtg, Gsv, Other };

struct GpsFix {
    UtcTime time{};
    UtcDate date{};
    bool timeValid{false};
    bool dateValid{false};

    int32_t latE7{0};  // degrees * 1e7 (as GPS_RAW_INT carries them)
    int32_t lonE7{0};
    double latDeg() const { return latE7 * 1e-7; }
    double lonDeg() const { return lonE7 * 1e-7; }
    bool positionValid{false};  // the latest GGA/RMC reported a fix with a position

    float altitudeMslM{0};  // above mean sea level (GGA)
    float geoidSeparationM{0};
    bool altitudeValid{false};

    float speedMps{0};   // over ground
    float courseRad{0};  // over ground, from true north, [0, 2 pi)
    bool speedValid{false};
    bool courseValid{false};

    FixType fixType{FixType::NoGps};
    uint8_t ggaQuality{0};    // 0 no fix, 1 GPS, 2 DGPS, 4/5 RTK, 6 dead reckoning
    char rmcStatus{'V'};      // A valid, V warning
    char modeIndicator{'N'};  // NMEA 2.3+: A autonomous, D differential, E estimated, N none
    char navStatus{'\0'};     // NMEA 4.10 RMC: S safe, C caution, U unsafe, V not valid
    uint8_t gsaSystemId{0};   // NMEA 4.10 GSA: 1 GPS, 2 GLONASS, 3 Galileo, 4 BeiDou

    uint8_t satellitesUsed{0};     // GGA
    uint8_t satellitesVisible{0};  // GSV, summed over the constellations
    float hdop{0}, vdop{0}, pdop{0};
    bool hdopValid{false}, vdopValid{false}, pdopValid{false};

    uint64_t positionTimeUs{0};   // receive time of the latest valid position
    uint64_t sentenceTimeUs{0};   // receive time of the latest good sentence
    uint32_t positionUpdates{0};  // count of valid position updates (a change means a new fix)
};

struct NmeaCounters {
    uint32_t good{0};  // checksum and fields fine (including types we ignore)
    uint32_t badChecksum{0};
    uint32_t missingChecksum{0};  // no '*hh': rejected
    uint32_t unknown{0};          // checksum fine, talker or sentence type not handled
    uint32_t malformed{0};        // checksum fine, fields wrong (count, format, range)
    uint32_t truncated{0};        // a '$' or a control byte arrived before the line ended
    uint32_t overlong{0};         // longer than kMaxSentence
    uint32_t garbageBytes{0};     // bytes outside any sentence
};

class NmeaParser {
  public:
    // 82 characters is the standard's limit; some receivers exceed it (GSV with signal ids).
    static constexpr size_t kMaxSentence = 120;
    static constexpr size_t kMaxFields = 24;

    // Returns true when the byte completed a good sentence that updated the fix.
    bool feed(uint8_t byte, uint64_t nowUs) {
        if (byte == '$') {
            if (state_ == State::InSentence) ++counters_.truncated;
            state_ = State::InSentence;
            length_ = 0;
            return false;
        }
        if (byte == '\r' || byte == '\n') {
            const bool wasInSentence = state_ == State::InSentence;
            state_ = State::Idle;
            return wasInSentence ? processLine(nowUs) : false;
        }
        switch (state_) {
            case State::Idle:
                ++counters_.garbageBytes;
                return false;
            case State::Overlong:
                return false;
            case State::InSentence:
                break;
        }
        if (byte < 0x20 || byte > 0x7E) {
            ++counters_.truncated;
            state_ = State::Idle;
            return false;
        }
        if (length_ >= kMaxSentence) {
            ++counters_.overlong;
            state_ = State::Overlong;
            return false;
        }
        line_[length_++] = static_cast<char>(byte);
        return false;
    }

    const GpsFix& fix() const { return fix_; }
    const NmeaCounters& counters() const { return counters_; }
    // The type of the latest good sentence (None before the first): after feed() returned true,
    // the one it completed. A GGA closes a receiver's epoch.
    SentenceType lastSentence() const { return lastSentence_; }

    // The fix type a consumer should report at `nowUs`: NoGps when nothing good was heard for
    // `timeoutUs` (receiver unplugged or silent).
    // `nowUs` may be a little before the last sentence's time (the firmware asks with the
    // cycle's scheduled start, after reading the UART at the current time): that is age 0.
    FixType fixTypeAt(uint64_t nowUs, uint64_t timeoutUs = 2000000) const {
        const uint64_t age = nowUs > fix_.sentenceTimeUs ? nowUs - fix_.sentenceTimeUs : 0;
        if (counters_.good == 0 || age > timeoutUs) return FixType::NoGps;
        return fix_.fixType;
    }
    // Seconds since the latest valid position (a large number when there never was one).
    float positionAgeSeconds(uint64_t nowUs) const {
        if (fix_.positionUpdates == 0) return 1e9f;
        if (nowUs <= fix_.positionTimeUs) return 0.0f;
        return static_cast<float>(nowUs - fix_.positionTimeUs) * 1e-6f;
    }

  private:
    enum class State : uint8_t { Idle, InSentence, Overlong };

    static int hexValue(char c) {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        return -1;
    }

    bool processLine(uint64_t nowUs) {
        size_t star = length_;
        for (size_t i = 0; i < length_; ++i)
            if (line_[i] == '*') {
                star = i;
                break;
            }
        if (star == length_) {
            ++counters_.missingChecksum;
            return false;
        }
        if (length_ != star + 3 || hexValue(line_[star + 1]) < 0 || hexValue(line_[star + 2]) < 0) {
            ++counters_.badChecksum;
            return false;
        }
        uint8_t sum = 0;
        for (size_t i = 0; i < star; ++i) sum = static_cast<uint8_t>(sum ^ line_[i]);
        if (sum != hexValue(line_[star + 1]) * 16 + hexValue(line_[star + 2])) {
            ++counters_.badChecksum;
            return false;
        }
        // Split into fields; field 0 is the address (talker + type).
        Field fields[kMaxFields];
        size_t count = 0;
        size_t start = 0;
        for (size_t i = 0; i <= star; ++i) {
            if (i == star || line_[i] == ',') {
                if (count == kMaxFields) {
                    ++counters_.malformed;
                    return false;
                }
                fields[count++] = Field{line_ + start, static_cast<uint8_t>(i - start)};
                start = i + 1;
            }
        }
        const Field& address = fields[0];
        if (address.length != 5 || !knownTalker(address.text)) {
            ++counters_.unknown;
            return false;
        }
        const char* type = address.text + 2;
        bool ok = false;
        SentenceType kind = SentenceType::Other;
        if (same(type, "GGA")) {
            kind = SentenceType::Gga;
            ok = parseGga(fields, count, nowUs);
        } else if (same(type, "RMC")) {
            kind = SentenceType::Rmc;
            ok = parseRmc(fields, count, nowUs);
        } else if (same(type, "GSA")) {
            kind = SentenceType::Gsa;
            ok = parseGsa(fields, count);
        } else if (same(type, "VTG")) {
            kind = SentenceType::Vtg;
            ok = parseVtg(fields, count);
        } else if (same(type, "GSV")) {
            kind = SentenceType::Gsv;
            ok = parseGsv(address.text, fields, count);
        } else if (same(type, "GLL") || same(type, "TXT") || same(type, "ZDA")) {
            ok = true;  // well-formed, nothing we need
        } else {
            ++counters_.unknown;
            return false;
        }
        if (!ok) {
            ++counters_.malformed;
            return false;
        }
        ++counters_.good;
        lastSentence_ = kind;
        fix_.sentenceTimeUs = nowUs;
        updateFixType();
        return true;
    }

    static bool same(const char* a, const char* b) {
        return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    }
    static bool knownTalker(const char* t) {
        if (t[0] != 'G') return false;
        return t[1] == 'P' || t[1] == 'N' || t[1] == 'L' || t[1] == 'A' || t[1] == 'B';
    }
    static bool okOrEmpty(FieldResult r) { return r != FieldResult::Bad; }
    // Empty, or read and within [lo, hi]: a value no receiver sends makes the sentence malformed
    // (a course of 1e10 deg once hung the loop that wrapped it; an altitude of 1e11 m overflows
    // GPS_RAW_INT's millimetres).
    static bool okInRange(FieldResult r, float value, float lo, float hi) {
        return r == FieldResult::Empty || (r == FieldResult::Ok && value >= lo && value <= hi);
    }
    static constexpr float kMaxAltitudeM = 100000.0f;   // GPS_RAW_INT alt is int32 mm
    static constexpr float kMaxDop = 99.99f;            // the largest DOP NMEA writes
    static constexpr float kMaxSpeedKnots = 100000.0f;  // GPS_RAW_INT vel saturates at 655 m/s

    // Validates everything first, then commits: a malformed sentence changes nothing.
    bool parseGga(const Field* f, size_t count, uint64_t nowUs) {
        if (count < 15) return false;
        UtcTime time;
        int32_t lat = 0, lon = 0;
        uint32_t quality = 0, used = 0;
        float hdop = 0, altitude = 0, separation = 0;
        const FieldResult rTime = parseTime(f[1], time);
        const FieldResult rLat = parseCoordinate(f[2], f[3], 2, lat);
        const FieldResult rLon = parseCoordinate(f[4], f[5], 3, lon);
        const FieldResult rQuality = parseUnsigned(f[6], quality);
        const FieldResult rUsed = parseUnsigned(f[7], used);
        const FieldResult rHdop = parseReal(f[8], hdop);
        const FieldResult rAlt = parseReal(f[9], altitude);
        const FieldResult rSep = parseReal(f[11], separation);
        if (!okOrEmpty(rTime) || !okOrEmpty(rLat) || !okOrEmpty(rLon) || !okOrEmpty(rQuality) ||
            !okOrEmpty(rUsed) || !okInRange(rHdop, hdop, 0, kMaxDop) ||
            !okInRange(rAlt, altitude, -kMaxAltitudeM, kMaxAltitudeM) ||
            !okInRange(rSep, separation, -kMaxAltitudeM, kMaxAltitudeM) || quality > 8 || used > 99)
            return false;
        if (rTime == FieldResult::Ok) setTime(time);
        fix_.ggaQuality = static_cast<uint8_t>(quality);
        haveGga_ = true;
        fix_.satellitesUsed = static_cast<uint8_t>(used);
        if (rHdop == FieldResult::Ok) fix_.hdop = hdop;
        fix_.hdopValid = rHdop == FieldResult::Ok;
        const bool hasFix = quality > 0;
        const bool position = hasFix && rLat == FieldResult::Ok && rLon == FieldResult::Ok;
        if (position) setPosition(lat, lon, nowUs);
        fix_.positionValid = position;
        fix_.altitudeValid = hasFix && rAlt == FieldResult::Ok;
        if (fix_.altitudeValid) fix_.altitudeMslM = altitude;
        if (rSep == FieldResult::Ok) fix_.geoidSeparationM = separation;
        return true;
    }

    bool parseRmc(const Field* f, size_t count, uint64_t nowUs) {
        if (count < 12) return false;  // NMEA 2.0: 11 data fields; 2.3 adds mode, 4.10 nav status
        UtcTime time;
        UtcDate date;
        int32_t lat = 0, lon = 0;
        float knots = 0, courseDeg = 0;
        const FieldResult rTime = parseTime(f[1], time);
        const char status = f[2].first();
        const FieldResult rLat = parseCoordinate(f[3], f[4], 2, lat);
        const FieldResult rLon = parseCoordinate(f[5], f[6], 3, lon);
        const FieldResult rSpeed = parseReal(f[7], knots);
        const FieldResult rCourse = parseReal(f[8], courseDeg);
        const FieldResult rDate = parseDate(f[9], date);
        if (!okOrEmpty(rTime) || (status != 'A' && status != 'V') || !okOrEmpty(rLat) ||
            !okOrEmpty(rLon) || !okInRange(rSpeed, knots, 0, kMaxSpeedKnots) ||
            !okInRange(rCourse, courseDeg, 0, 360) || !okOrEmpty(rDate))
            return false;
        const char mode = count > 12 ? f[12].first() : '\0';
        if (rTime == FieldResult::Ok) setTime(time);
        if (rDate == FieldResult::Ok) {
            fix_.date = date;
            fix_.dateValid = true;
        }
        fix_.rmcStatus = status;
        haveRmc_ = true;
        if (mode != '\0') fix_.modeIndicator = mode;
        if (count > 13) fix_.navStatus = f[13].first();
        const bool valid = status == 'A' && mode != 'N';
        const bool position = valid && rLat == FieldResult::Ok && rLon == FieldResult::Ok;
        if (position) setPosition(lat, lon, nowUs);
        if (!haveGga_) fix_.positionValid = position;
        setVelocity(valid, rSpeed == FieldResult::Ok, knots * 0.514444f, rCourse == FieldResult::Ok,
                    courseDeg);
        return true;
    }

    bool parseGsa(const Field* f, size_t count) {
        if (count < 18) return false;  // 17 data fields; NMEA 4.10 adds the system id
        uint32_t navMode = 0, systemId = 0;
        float pdop = 0, hdop = 0, vdop = 0;
        const FieldResult rMode = parseUnsigned(f[2], navMode);
        const FieldResult rP = parseReal(f[15], pdop);
        const FieldResult rH = parseReal(f[16], hdop);
        const FieldResult rV = parseReal(f[17], vdop);
        const FieldResult rSystem =
            count > 18 ? parseUnsigned(f[18], systemId) : FieldResult::Empty;
        if (rMode != FieldResult::Ok || navMode < 1 || navMode > 3 ||
            !okInRange(rP, pdop, 0, kMaxDop) || !okInRange(rH, hdop, 0, kMaxDop) ||
            !okInRange(rV, vdop, 0, kMaxDop) || !okOrEmpty(rSystem))
            return false;
        gsaNavMode_ = static_cast<uint8_t>(navMode);
        fix_.pdopValid = rP == FieldResult::Ok && navMode > 1;
        fix_.vdopValid = rV == FieldResult::Ok && navMode > 1;
        if (fix_.pdopValid) fix_.pdop = pdop;
        if (fix_.vdopValid) fix_.vdop = vdop;
        if (!haveGga_ && rH == FieldResult::Ok) {
            fix_.hdop = hdop;
            fix_.hdopValid = navMode > 1;
        }
        if (rSystem == FieldResult::Ok) fix_.gsaSystemId = static_cast<uint8_t>(systemId);
        return true;
    }

    bool parseVtg(const Field* f, size_t count) {
        if (count < 9) return false;  // 8 data fields; NMEA 2.3 adds the mode
        float courseDeg = 0, knots = 0, kph = 0;
        const FieldResult rCourse = parseReal(f[1], courseDeg);
        const FieldResult rKnots = parseReal(f[5], knots);
        const FieldResult rKph = parseReal(f[7], kph);
        if (!okInRange(rCourse, courseDeg, 0, 360) ||
            !okInRange(rKnots, knots, 0, kMaxSpeedKnots) ||
            !okInRange(rKph, kph, 0, kMaxSpeedKnots * 1.852f))
            return false;
        const char mode = count > 9 ? f[9].first() : '\0';
        const bool valid = mode != 'N';
        const bool haveSpeed = rKph == FieldResult::Ok || rKnots == FieldResult::Ok;
        const float speed = rKph == FieldResult::Ok ? kph / 3.6f : knots * 0.514444f;
        setVelocity(valid, haveSpeed, speed, rCourse == FieldResult::Ok, courseDeg);
        return true;
    }

    bool parseGsv(const char* talker, const Field* f, size_t count) {
        if (count < 4) return false;
        uint32_t messages = 0, number = 0, inView = 0;
        if (parseUnsigned(f[1], messages) != FieldResult::Ok ||
            parseUnsigned(f[2], number) != FieldResult::Ok ||
            !okOrEmpty(parseUnsigned(f[3], inView)) || number < 1 || number > messages ||
            inView > 99)
            return false;
        // Blocks of 4 per satellite, optionally followed by the NMEA 4.10 signal id.
        const size_t satelliteFields = count - 4;
        if (satelliteFields % 4 != 0 && satelliteFields % 4 != 1) return false;
        int system = 0;
        switch (talker[1]) {
            case 'P':
                system = 0;
                break;
            case 'L':
                system = 1;
                break;
            case 'A':
                system = 2;
                break;
            case 'B':
                system = 3;
                break;
            default:
                system = 4;
                break;
        }
        visibleBySystem_[system] = static_cast<uint8_t>(inView);
        uint32_t total = 0;
        for (uint8_t n : visibleBySystem_) total += n;
        fix_.satellitesVisible = static_cast<uint8_t>(total > 255 ? 255 : total);
        return true;
    }

    void setTime(const UtcTime& time) {
        fix_.time = time;
        fix_.timeValid = true;
    }

    void setPosition(int32_t latE7, int32_t lonE7, uint64_t nowUs) {
        // GGA and RMC of one epoch carry the same position: count it once.
        if (fix_.positionUpdates == 0 || latE7 != fix_.latE7 || lonE7 != fix_.lonE7 ||
            nowUs - fix_.positionTimeUs > 500000)
            ++fix_.positionUpdates;
        fix_.latE7 = latE7;
        fix_.lonE7 = lonE7;
        fix_.positionTimeUs = nowUs;
    }

    void setVelocity(bool valid, bool haveSpeed, float speedMps, bool haveCourse, float courseDeg) {
        fix_.speedValid = valid && haveSpeed;
        if (fix_.speedValid) fix_.speedMps = speedMps;
        fix_.courseValid = valid && haveCourse && haveSpeed;
        if (fix_.courseValid) {
            // The parsers accept [0, 360] only: 360 is north.
            fix_.courseRad = (courseDeg >= 360.0f ? 0.0f : courseDeg) * units::radPerDeg<float>;
        }
    }

    void updateFixType() {
        bool hasFix;
        if (haveGga_)
            hasFix = fix_.ggaQuality > 0;
        else if (haveRmc_)
            hasFix = fix_.rmcStatus == 'A';
        else
            hasFix = gsaNavMode_ > 1;
        if (!hasFix) {
            fix_.fixType = FixType::NoFix;
        } else if (gsaNavMode_ >= 2) {
            fix_.fixType = static_cast<FixType>(gsaNavMode_);
        } else {
            fix_.fixType = fix_.altitudeValid ? FixType::Fix3D : FixType::Fix2D;
        }
    }

    char line_[kMaxSentence];
    size_t length_{0};
    State state_{State::Idle};
    GpsFix fix_{};
    NmeaCounters counters_{};
    SentenceType lastSentence_{SentenceType::None};
    bool haveGga_{false};
    bool haveRmc_{false};
    uint8_t gsaNavMode_{0};
    uint8_t visibleBySystem_[5]{};
};

}  // namespace imu::fw::gps
