#include "io/sim_csv.hpp"

#include <ostream>
#include <string>

#include "io/text_format.hpp"

namespace imu::io {

CountsCsvWriter::CountsCsvWriter(std::ostream& out, bool header) : out_(out) {
    if (header)
        out_ << "t,gyro_x,gyro_y,gyro_z,gyro_temp,accel_x,accel_y,accel_z,mag_x,mag_y,mag_z,"
                "mag_new\n";
}

void CountsCsvWriter::write(double t, const sim::RawCounts& c) {
    std::string line;
    appendFormatted(line, "%.6f,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d\n", t, c.gyro[0], c.gyro[1],
                    c.gyro[2], c.gyroTemperature, c.accel[0], c.accel[1], c.accel[2], c.mag[0],
                    c.mag[1], c.mag[2], c.magNew ? 1 : 0);
    out_ << line;
}

GpsCsvWriter::GpsCsvWriter(std::ostream& out, bool header) : out_(out) {
    if (header) out_ << "t,lat_deg,lon_deg,alt_m,speed_mps,course_deg,fix_type,satellites,hdop\n";
}

void GpsCsvWriter::write(const sim::GpsFix& f) {
    std::string line;
    if (f.valid()) {
        appendFormatted(line, "%.6f,%.9f,%.9f,%.3f,%.3f,%.3f,%d,%d,%.2f\n", f.t, f.latDeg, f.lonDeg,
                        f.altM, f.speedMps, f.courseRad * 180.0 / 3.14159265358979323846,
                        static_cast<int>(f.fixType), f.satellites, f.hdop);
    } else {
        appendFormatted(line, "%.6f,,,,,,0,%d,%.2f\n", f.t, f.satellites, f.hdop);
    }
    out_ << line;
}

}  // namespace imu::io
