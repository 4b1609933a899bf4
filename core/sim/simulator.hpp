#pragma once
// The simulator: a trajectory, the GY-85 model and (for drive) a GPS receiver, stepped at a fixed
// rate. Seeded and reproducible: the same profile, config and seed give identical output.
//   Simulator sim(ProfileKind::Tumble, SimConfig{}, 42);
//   SimStep s;
//   while (sim.next(s)) use(s.truth, s.counts, s.imu, s.imuMagCalibrated, s.gps);
#include <cstdint>
#include <memory>
#include <optional>

#include "estimation/imu_sample.hpp"
#include "sim/gps_fix.hpp"
#include "sim/gy85_model.hpp"
#include "sim/trajectory.hpp"

namespace imu::sim {

struct SimConfig {
    double rateHz = 100.0;
    double durationS = 60.0;
    // The geomagnetic field at the site, uT, NED. Default: WMM2025 near Hanoi in late 2026
    // (F 45.7 uT, I 31.9 deg, D -1.74 deg); callers with a WMM should pass the model's value.
    quat::Vec3<double> earthFieldNedUt = quat::Vec3<double>(38.77, -1.18, 24.15);
    ProfileOptions profile;
    Gy85Config sensor;
    GpsConfig gps;
    bool gpsEnabled = false;  // on by default for the drive profile (see Simulator ctor)
};

struct SimStep {
    long index = 0;
    TruthState truth;
    RawCounts counts;
    ImuSample<double> imu;               // SI from counts, magnetometer distorted (scale only)
    ImuSample<double> imuMagCalibrated;  // same, magnetometer with the true iron removed
    quat::Vec3<double> gyroBiasRadS = quat::Vec3<double>::Zero();  // true bias now
    std::optional<GpsFix> gps;  // set on the steps where a fix is due
};

class Simulator {
  public:
    // gpsEnabled is forced on for ProfileKind::Drive. The trajectory's own magnetic disturbances
    // (magdisturbance) are appended to config.sensor.magDisturbances (see config()).
    Simulator(ProfileKind profile, const SimConfig& config, std::uint64_t seed);
    Simulator(std::unique_ptr<Trajectory> trajectory, const SimConfig& config, std::uint64_t seed);

    // Fills the next step; false after durationS (samples at t = k / rateHz, k < rate*duration).
    bool next(SimStep& step);

    long sampleCount() const;
    const Trajectory& trajectory() const { return *trajectory_; }
    const Gy85Model& sensor() const { return sensor_; }
    const SimConfig& config() const { return config_; }
    std::uint64_t seed() const { return seed_; }

  private:
    std::unique_ptr<Trajectory> trajectory_;
    SimConfig config_;
    std::uint64_t seed_;
    Gy85Model sensor_;
    std::optional<GpsSimulator> gps_;
    long index_ = 0;
    long nextGpsIndex_ = 0;
};

}  // namespace imu::sim
