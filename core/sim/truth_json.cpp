#include "sim/truth_json.hpp"

#include <Eigen/LU>
#include <cstdio>
#include <string>

namespace imu::sim {
namespace {

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

std::string vec(const quat::Vec3<double>& v) {
    return "[" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + "]";
}

std::string mat(const quat::Mat3<double>& m) {
    std::string s = "[";
    for (int i = 0; i < 3; ++i) {
        s += (i ? ", " : "") + vec(m.row(i).transpose());
    }
    return s + "]";
}

}  // namespace

std::string truthJson(const Simulator& sim) {
    const SimConfig& c = sim.config();
    const Gy85Distortion& d = sim.sensor().distortion();
    std::string j = "{\n";
    j += "  \"seed\": " + std::to_string(sim.seed()) + ",\n";
    j += "  \"profile\": \"" + std::string(profileName(sim.trajectory().kind())) + "\",\n";
    j += "  \"rate_hz\": " + num(c.rateHz) + ",\n";
    j += "  \"duration_s\": " + num(c.durationS) + ",\n";
    j += "  \"samples\": " + std::to_string(sim.sampleCount()) + ",\n";
    j += "  \"site\": {\"lat_deg\": " + num(c.profile.site.latDeg) +
         ", \"lon_deg\": " + num(c.profile.site.lonDeg) +
         ", \"alt_m\": " + num(c.profile.site.altM) + "},\n";
    j += "  \"earth_field_ned_ut\": " + vec(sim.sensor().earthFieldNedUt()) + ",\n";
    j += "  \"gyro_bias_rad_s\": " + vec(d.gyroBiasRadS) + ",\n";
    j += "  \"gyro_bias_end_rad_s\": " + vec(sim.sensor().currentGyroBias()) + ",\n";
    j += "  \"gyro_bias_random_walk_rad_s_per_rt_s\": " + num(c.sensor.gyroBiasRandomWalk) + ",\n";
    j += "  \"gyro_misalignment\": " + mat(d.gyroMisalignment) + ",\n";
    j += "  \"accel_offset_m_s2\": " + vec(d.accelOffset) + ",\n";
    j += "  \"accel_misalignment\": " + mat(d.accelMisalignment) + ",\n";
    j += "  \"mag_model\": \"measured = soft_iron * (R^T field) + hard_iron + noise\",\n";
    j += "  \"mag_hard_iron_ut\": " + vec(d.magHardIronUt) + ",\n";
    j += "  \"mag_soft_iron\": " + mat(d.magSoftIron) + ",\n";
    j += "  \"mag_soft_iron_inverse\": " + mat(d.magSoftIron.inverse()) + ",\n";
    j += "  \"mag_noise_ut\": " + num(c.sensor.magNoiseUt) + ",\n";
    j += "  \"mag_lsb_per_ut\": " + num(gy85::hmc5883l::kLsbPerMicroTesla) + ",\n";
    j += "  \"mag_disturbances\": [";
    for (size_t i = 0; i < c.sensor.magDisturbances.size(); ++i) {
        const auto& m = c.sensor.magDisturbances[i];
        j += std::string(i ? ", " : "") + "{\"start_s\": " + num(m.startS) +
             ", \"end_s\": " + num(m.endS) + ", \"field_ned_ut\": " + vec(m.fieldNedUt) +
             ", \"ramp_s\": " + num(m.rampS) + ", \"period_s\": " + num(m.periodS) + "}";
    }
    j += "],\n";
    j += "  \"gps_enabled\": " +
         std::string(c.gpsEnabled || sim.trajectory().kind() == ProfileKind::Drive ? "true"
                                                                                   : "false") +
         ",\n";
    j += "  \"gps_rate_hz\": " + num(c.gps.rateHz) + ",\n";
    j += "  \"gps_outages\": [";
    for (size_t i = 0; i < c.gps.outages.size(); ++i) {
        const auto& o = c.gps.outages[i];
        j += std::string(i ? ", " : "") + "{\"start_s\": " + num(o.startS) +
             ", \"end_s\": " + num(o.endS) + "}";
    }
    j += "]\n}\n";
    return j;
}

}  // namespace imu::sim
