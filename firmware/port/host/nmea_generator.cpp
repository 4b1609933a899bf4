#include "port/host/nmea_generator.hpp"

#include <cmath>
#include <cstdio>

#include "math/units.hpp"

namespace imu::fw::host {
namespace {

std::string format(const char* fmt, double a) {
    char buf[48];
    std::snprintf(buf, sizeof buf, fmt, a);
    return buf;
}

// ddmm.mmmmm,N (or dddmm.mmmmm,E)
std::string coordinate(double deg, int degreeDigits, char positive, char negative) {
    const char hemisphere = deg < 0 ? negative : positive;
    deg = std::fabs(deg);
    int whole = static_cast<int>(deg);
    double minutes = (deg - whole) * 60.0;
    if (minutes >= 59.999995) {
        minutes = 0;
        ++whole;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%0*d%08.5f,%c", degreeDigits, whole, minutes, hemisphere);
    return buf;
}

bool isLeap(int y) {
    return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

int daysInMonth(int y, int m) {
    static const int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    return m == 2 && isLeap(y) ? 29 : kDays[m - 1];
}

}  // namespace

uint8_t NmeaGenerator::checksum(const std::string& body) {
    uint8_t sum = 0;
    for (char c : body) sum = static_cast<uint8_t>(sum ^ static_cast<uint8_t>(c));
    return sum;
}

std::string NmeaGenerator::sentence(const std::string& body) {
    char tail[8];
    std::snprintf(tail, sizeof tail, "*%02X\r\n", checksum(body));
    return "$" + body + tail;
}

std::string NmeaGenerator::timeField(double t) const {
    double s = std::fmod(start_.secondsOfDay + t, 86400.0);
    const int h = static_cast<int>(s / 3600);
    s -= h * 3600;
    const int m = static_cast<int>(s / 60);
    s -= m * 60;
    char buf[16];
    std::snprintf(buf, sizeof buf, "%02d%02d%05.2f", h, m, std::floor(s * 100 + 1e-6) / 100);
    return buf;
}

std::string NmeaGenerator::dateField(double t) const {
    int y = start_.year, mo = start_.month, d = start_.day;
    long days = static_cast<long>(std::floor((start_.secondsOfDay + t) / 86400.0));
    while (days-- > 0) {
        if (++d > daysInMonth(y, mo)) {
            d = 1;
            if (++mo > 12) {
                mo = 1;
                ++y;
            }
        }
    }
    char buf[16];
    std::snprintf(buf, sizeof buf, "%02d%02d%02d", d, mo, y % 100);
    return buf;
}

std::string NmeaGenerator::epoch(const sim::GpsFix& fix) {
    const bool valid = fix.valid();
    const std::string time = timeField(fix.t);
    const double knots = fix.speedMps / 0.514444;
    const std::string course = format("%.2f", units::radToDeg(fix.courseRad));
    const std::string lat = coordinate(fix.latDeg, 2, 'N', 'S');
    const std::string lon = coordinate(fix.lonDeg, 3, 'E', 'W');
    std::string out;
    if (valid) {
        out += sentence("GPRMC," + time + ",A," + lat + "," + lon + "," + format("%.3f", knots) +
                        "," + course + "," + dateField(fix.t) + ",,,A");
        out += sentence("GPVTG," + course + ",T,,M," + format("%.3f", knots) + ",N," +
                        format("%.3f", fix.speedMps * 3.6) + ",K,A");
        out += sentence("GPGGA," + time + "," + lat + "," + lon + ",1," +
                        format("%02.0f", fix.satellites) + "," + format("%.2f", fix.hdop) + "," +
                        format("%.1f", fix.altM) + ",M,0.0,M,,");
    } else {
        out += sentence("GPRMC," + time + ",V,,,,,,," + dateField(fix.t) + ",,,N");
        out += sentence("GPVTG,,,,,,,,,N");
        out += sentence("GPGGA," + time + ",,,,,0,00,99.99,,,,,,");
    }
    const long second = static_cast<long>(std::floor(fix.t));
    if (second != lastSlowSecond_) {
        lastSlowSecond_ = second;
        std::string gsa = valid
                              ? (fix.fixType == sim::GpsFixType::Fix3D ? "GPGSA,A,3" : "GPGSA,A,2")
                              : "GPGSA,A,1";
        const int used = valid ? fix.satellites : 0;
        for (int i = 0; i < 12; ++i)
            gsa += i < used ? format(",%02.0f", 2.0 + 3 * i) : std::string(",");
        gsa += valid ? "," + format("%.2f", fix.hdop * 1.6) + "," + format("%.2f", fix.hdop) + "," +
                           format("%.2f", fix.hdop * 1.3)
                     : ",99.99,99.99,99.99";
        out += sentence(gsa);
        const int inView = valid ? fix.satellites + 2 : 4;
        const int messages = (inView + 3) / 4;
        for (int msg = 0; msg < messages; ++msg) {
            std::string gsv = "GPGSV," + std::to_string(messages) + "," + std::to_string(msg + 1) +
                              "," + format("%02.0f", inView);
            for (int k = msg * 4; k < inView && k < msg * 4 + 4; ++k) {
                const int snr = valid ? 30 + (k * 7) % 18 : 0;
                gsv += "," + format("%02.0f", 2.0 + 3 * k) + "," +
                       format("%02.0f", 15.0 + (k * 23) % 70) + "," +
                       format("%03.0f", (k * 47) % 360 * 1.0) + "," +
                       (snr > 0 ? format("%02.0f", snr) : std::string(""));
            }
            out += sentence(gsv);
        }
    }
    return out;
}

}  // namespace imu::fw::host
