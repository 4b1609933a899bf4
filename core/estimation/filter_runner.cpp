#include "estimation/filter_runner.hpp"

#include "estimation/ekf.hpp"

namespace imu::estimation {

std::optional<FilterKind> parseFilterKind(std::string_view name) {
    if (name == "ekf") return FilterKind::Ekf;
    if (name == "madgwick") return FilterKind::Madgwick;
    if (name == "mahony") return FilterKind::Mahony;
    return std::nullopt;
}

const char* filterName(FilterKind kind) {
    switch (kind) {
        case FilterKind::Ekf:
            return "ekf";
        case FilterKind::Madgwick:
            return "madgwick";
        case FilterKind::Mahony:
            return "mahony";
    }
    return "?";
}

namespace {

template <typename Filter>
RunResult runAny(Filter& filter, const std::vector<ImuSample<double>>& samples,
                 const RunOptions& options) {
    if (options.magneticReference) filter.setMagneticReference(*options.magneticReference);
    RunResult result;
    result.records.reserve(samples.size());
    for (const auto& s : samples) {
        filter.step(s);
        if (!filter.initialised()) {
            ++result.samplesBeforeInit;
            continue;
        }
        result.records.push_back({s.t, filter.attitude()});
    }
    result.finalGyroBias = filter.gyroBias();
    return result;
}

}  // namespace

RunResult runFilter(const std::vector<ImuSample<double>>& samples, const RunOptions& options) {
    switch (options.kind) {
        case FilterKind::Ekf: {
            Ekf<double> ekf(options.ekf);
            RunResult r = runAny(ekf, samples, options);
            r.ekfCounters = ekf.status().counters;
            return r;
        }
        case FilterKind::Madgwick: {
            Madgwick<double> f(options.madgwick);
            return runAny(f, samples, options);
        }
        case FilterKind::Mahony: {
            Mahony<double> f(options.mahony);
            return runAny(f, samples, options);
        }
    }
    return {};
}

}  // namespace imu::estimation
