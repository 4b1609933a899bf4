#pragma once
// The NMEA test captures (tests/firmware/data) and what each epoch must be reported as: the
// position of every GGA, read here with plain string handling, independently of the firmware's
// parser.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace imu::test {

struct CaptureEpoch {
    std::int32_t latE7 = 0;
    std::int32_t lonE7 = 0;
    int quality = 0;
};

inline std::string capturePath(const std::string& name) {
    return std::string(IMU_NMEA_CAPTURES) + "/" + name;
}

// ddmm.mmmm... / dddmm.mmmm... and the hemisphere as degrees * 1e7, rounded.
inline std::int32_t captureCoordinateE7(const std::string& value, const std::string& hemisphere,
                                        int degreeDigits) {
    const double degrees = std::stod(value.substr(0, std::size_t(degreeDigits)));
    const double minutes = std::stod(value.substr(std::size_t(degreeDigits)));
    const double e7 = std::round(degrees * 1e7 + minutes * 1e7 / 60.0);
    return static_cast<std::int32_t>(hemisphere == "S" || hemisphere == "W" ? -e7 : e7);
}

inline std::vector<CaptureEpoch> captureEpochs(const std::string& path) {
    std::vector<CaptureEpoch> out;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.size() < 7 || line.compare(3, 3, "GGA") != 0) continue;
        std::vector<std::string> f;
        std::stringstream s(line.substr(0, line.find('*')));
        for (std::string field; std::getline(s, field, ',');) f.push_back(field);
        CaptureEpoch e;
        e.latE7 = captureCoordinateE7(f[2], f[3], 2);
        e.lonE7 = captureCoordinateE7(f[4], f[5], 3);
        e.quality = std::stoi(f[6]);
        out.push_back(e);
    }
    return out;
}

inline const std::vector<std::string>& captureNames() {
    static const std::vector<std::string> names{"lea5h.nmea", "ublox8.nmea", "f9p_hp.nmea"};
    return names;
}

}  // namespace imu::test
