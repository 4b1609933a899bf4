#include "sim/simulated_accuracy.hpp"

#include <string>

#include "estimation/filter_runner.hpp"
#include "sim/simulator.hpp"

namespace imu::sim {

SimulatedAccuracy simulatedAccuracy(ProfileKind profile, double durationS, std::uint64_t seed,
                                    double settleS) {
    SimConfig config;
    config.durationS = durationS;
    Simulator simulator(profile, config, seed);
    std::vector<ImuSample<double>> samples;
    std::vector<estimation::AttitudeRecord> truth;
    SimStep step;
    while (simulator.next(step)) {
        samples.push_back(step.imuMagCalibrated);
        truth.push_back({step.truth.t, step.truth.attitude});
    }
    SimulatedAccuracy out;
    out.samples = samples.size();
    for (auto kind : {estimation::FilterKind::Ekf, estimation::FilterKind::Madgwick,
                      estimation::FilterKind::Mahony}) {
        estimation::RunOptions options;
        options.kind = kind;
        options.magneticReference = config.earthFieldNedUt;
        const auto run = estimation::runFilter(samples, options);
        out.rows.push_back({std::string(profileName(profile)) + " " + estimation::filterName(kind),
                            estimation::compareAttitudes(truth, run.records, settleS)});
    }
    return out;
}

}  // namespace imu::sim
