#pragma once
// Simulated GPS receiver (u-blox 5 style fixes) fed by a trajectory's true position.
#include <cstdint>
#include <vector>

#include "sim/rng.hpp"
#include "sim/truth_state.hpp"

namespace imu::sim {

enum class GpsFixType : std::uint8_t { None = 0, Fix2D = 2, Fix3D = 3 };

struct GpsFix {
    double t = 0;  // s, simulation time of the fix
    double latDeg = 0;
    double lonDeg = 0;
    double altM = 0;       // above the ellipsoid
    double speedMps = 0;   // ground speed
    double courseRad = 0;  // course over ground, from north, clockwise, [0, 2 pi)
    GpsFixType fixType = GpsFixType::None;
    int satellites = 0;
    double hdop = 99.99;
    bool valid() const { return fixType != GpsFixType::None; }
};

struct GpsOutage {
    double startS = 0;
    double endS = 0;
};

struct GpsConfig {
    double rateHz = 1.0;            // 1..5
    double horizontalSigmaM = 1.5;  // per fix, first-order Gauss-Markov
    double verticalSigmaM = 3.0;
    double errorCorrelationS = 30.0;
    double speedSigmaMps = 0.05;
    int satellites = 9;
    double hdop = 0.9;
    std::vector<GpsOutage> outages{{40.0, 55.0}};  // no fix in [start, end)
};

class GpsSimulator {
  public:
    GpsSimulator(const GpsConfig& config, std::uint64_t seed);
    // The fix the receiver reports for this true state (call at the fix times, in order).
    GpsFix fix(const TruthState& truth);
    const GpsConfig& config() const { return config_; }

  private:
    GpsConfig config_;
    Rng rng_;
    double lastT_ = -1;
    double errNorth_ = 0, errEast_ = 0, errDown_ = 0;
};

}  // namespace imu::sim
