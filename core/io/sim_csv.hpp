#pragma once
// CSV outputs of the simulator beyond the IMU file: raw register counts and GPS fixes.
//   counts: t,gyro_x,gyro_y,gyro_z,gyro_temp,accel_x,accel_y,accel_z,mag_x,mag_y,mag_z,mag_new
//   gps   : t,lat_deg,lon_deg,alt_m,speed_mps,course_deg,fix_type,satellites,hdop
#include <iosfwd>

#include "sim/gps_fix.hpp"
#include "sim/gy85_model.hpp"

namespace imu::io {

class CountsCsvWriter {
  public:
    explicit CountsCsvWriter(std::ostream& out, bool header = true);
    void write(double t, const sim::RawCounts& counts);

  private:
    std::ostream& out_;
};

class GpsCsvWriter {
  public:
    explicit GpsCsvWriter(std::ostream& out, bool header = true);
    void write(const sim::GpsFix& fix);

  private:
    std::ostream& out_;
};

}  // namespace imu::io
