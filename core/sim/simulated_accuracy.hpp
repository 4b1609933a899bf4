#pragma once
// The accuracy table's runs: one profile of the simulated GY-85 (calibrated magnetometer, the
// simulator's earth field as the magnetic reference) through the EKF, Madgwick and Mahony,
// scored against the truth after a settling time. bench_estimation_accuracy prints it and
// tests/estimation/test_accuracy_table.cpp holds the README's table.
#include <cstdint>
#include <vector>

#include "estimation/accuracy.hpp"
#include "sim/trajectory.hpp"

namespace imu::sim {

struct SimulatedAccuracy {
    std::vector<estimation::AccuracyRow> rows;  // EKF, Madgwick, Mahony, labelled "PROFILE FILTER"
    std::size_t samples = 0;
};

SimulatedAccuracy simulatedAccuracy(ProfileKind profile, double durationS, std::uint64_t seed,
                                    double settleS);

}  // namespace imu::sim
