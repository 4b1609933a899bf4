// Accuracy on real recordings: every NAME.csv with a NAME.truth.csv in a folder (body FRD input,
// truth body FLU in a z-up world of arbitrary heading, e.g. the RepoIMU T-stick set), run through
// the EKF, Madgwick and Mahony exactly as `imustation-cli ekf --frame enu` would, scored with the
// benchmarks' error split (heading-free: the mean heading offset removed, whole run, no settling).
//   bench_real_data --data DIR [--filter ekf|madgwick|mahony] [--trial NAME]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "estimation/accuracy.hpp"
#include "estimation/filter_runner.hpp"
#include "estimation/reference_frames.hpp"
#include "io/imu_csv.hpp"
#include "math/frames.hpp"
#include "math/units.hpp"
#include "reference_floor.hpp"

namespace {

using namespace imu;
namespace fs = std::filesystem;

double gTruthShiftS = 0;  // --truth-shift S: the reference's time stamps moved by S
EkfParams<double> gEkf;   // --set NAME=VALUE changes one field

struct Trial {
    std::string name;
    std::vector<ImuSample<double>> samples;
    std::vector<estimation::AttitudeRecord> truth;  // as read: body FLU, z-up world
    bench::ReferenceAlignment alignment;            // diagnostic (reference_floor.hpp)
    std::vector<estimation::AttitudeRecord> alignedTruth;
};

bool loadTrial(const fs::path& csv, Trial& out) {
    fs::path truthPath = csv;
    truthPath.replace_extension(".truth.csv");
    if (!fs::exists(truthPath)) return false;
    const io::ImuCsvData data = io::readImuCsvFile(csv.string());
    if (!data.ok() || data.samples.empty()) {
        std::fprintf(stderr, "%s: %s\n", csv.c_str(),
                     data.ok() ? "no samples" : data.error().c_str());
        return false;
    }
    const io::AttitudeCsvData truth = io::readAttitudeCsvFile(truthPath.string());
    if (!truth.openError.empty() || !truth.diagnostics.ok() || truth.rows.empty()) {
        std::fprintf(stderr, "%s: unreadable truth\n", truthPath.c_str());
        return false;
    }
    out.name = csv.stem().string();
    out.samples = data.samples;
    for (const auto& r : truth.rows) out.truth.push_back({r.t + gTruthShiftS, r.q});
    out.alignment = bench::alignReference(out.samples, out.truth, gEkf.gravity);
    out.alignedTruth = bench::alignedTruth(out.truth, out.alignment);
    return true;
}

struct Score {
    double total = 0, heading = 0, inclination = 0, inclinationMax = 0;
    // Diagnostic: the inclination RMS against the reference corrected by the mounting and world
    // tilt fitted to this filter's estimate (reference_frames.hpp).
    double inclinationFramesFitted = 0;
    quat::Vec3<double> mountingDeg = quat::Vec3<double>::Zero();  // M as a rotation vector, FLU
};

// --set NAME=VALUE: one EkfParams field, for trying a tuning on the whole set.
bool setParam(const std::string& spec) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos) return false;
    const std::string name = spec.substr(0, eq);
    const double v = std::strtod(spec.c_str() + eq + 1, nullptr);
    struct Field {
        const char* name;
        double EkfParams<double>::*member;
    };
    static const Field fields[] = {
        {"gyroNoise", &EkfParams<double>::gyroNoise},
        {"accelNoise", &EkfParams<double>::accelNoise},
        {"magNoise", &EkfParams<double>::magNoise},
        {"rateRandomWalk", &EkfParams<double>::rateRandomWalk},
        {"biasRandomWalk", &EkfParams<double>::biasRandomWalk},
        {"attitudeRandomWalk", &EkfParams<double>::attitudeRandomWalk},
        {"initialBiasSigma", &EkfParams<double>::initialBiasSigma},
        {"accelTimeConstant", &EkfParams<double>::accelTimeConstant},
        {"accelDeweightScale", &EkfParams<double>::accelDeweightScale},
        {"restTimeS", &EkfParams<double>::restTimeS},
        {"restGyroDeviation", &EkfParams<double>::restGyroDeviation},
        {"restMagDeviation", &EkfParams<double>::restMagDeviation},
        {"restMagTurn", &EkfParams<double>::restMagTurn},
        {"accelRecoveryDipMargin", &EkfParams<double>::accelRecoveryDipMargin},
        {"accelRecoveryRestS", &EkfParams<double>::accelRecoveryRestS},
        {"accelFilterDriftLimit", &EkfParams<double>::accelFilterDriftLimit},
        {"accelFilterBiasCoupling", &EkfParams<double>::accelFilterBiasCoupling},
        {"accelRejectThreshold", &EkfParams<double>::accelRejectThreshold},
        {"magNormTolerance", &EkfParams<double>::magNormTolerance},
        {"magDipTolerance", &EkfParams<double>::magDipTolerance},
        {"accelInnovationThreshold", &EkfParams<double>::accelInnovationThreshold},
        {"magInnovationThreshold", &EkfParams<double>::magInnovationThreshold},
        {"accelRecoveryVelocity", &EkfParams<double>::accelRecoveryVelocity},
        {"magRecoveryS", &EkfParams<double>::magRecoveryS},
        {"magRelearnS", &EkfParams<double>::magRelearnS},
        {"magTiltCoupling", &EkfParams<double>::magTiltCoupling},
        {"accelJumpLimit", &EkfParams<double>::accelJumpLimit},
        {"innovationGate", &EkfParams<double>::innovationGate},
        {"gyroRange", &EkfParams<double>::gyroRange},
        {"accelRange", &EkfParams<double>::accelRange},
        {"magRange", &EkfParams<double>::magRange},
        {"gyroJumpLimit", &EkfParams<double>::gyroJumpLimit},
        {"initAgreementAngle", &EkfParams<double>::initAgreementAngle},
        {"restRateLimit", &EkfParams<double>::restRateLimit},
        {"restAccelDeviation", &EkfParams<double>::restAccelDeviation},
        {"restFilterTimeS", &EkfParams<double>::restFilterTimeS},
        {"accelRecoveryGravityTolerance", &EkfParams<double>::accelRecoveryGravityTolerance},
        {"restRateNoise", &EkfParams<double>::restRateNoise},
        {"restBiasMismatch", &EkfParams<double>::restBiasMismatch},
    };
    for (const auto& f : fields)
        if (name == f.name) {
            gEkf.*f.member = v;
            return true;
        }
    return false;
}

// What the EKF's run shows besides its score: its counters, and how far the reference lets it
// go (reference_floor.hpp), as read and after the fixed alignment.
struct EkfDiagnostics {
    EkfCounters counters;
    bench::ReferenceFloor rest, alignedRest;
    Score aligned;  // the score against the aligned reference
    Score frames;   // the filter's score with its fitted frames
};

Score score(const Trial& trial, estimation::FilterKind kind, EkfDiagnostics* diagnostics) {
    estimation::RunOptions options;
    options.kind = kind;
    options.ekf = gEkf;
    estimation::RunResult run = estimation::runFilter(trial.samples, options);
    for (auto& r : run.records) r.q = frames::toFrame(r.q, EarthFrame::Enu);
    const auto scoreAgainst = [&](const std::vector<estimation::AttitudeRecord>& truth) {
        const estimation::AccuracyReport rep = estimation::compareAttitudes(
            truth, run.records, 0.0, estimation::HeadingReference::Free);
        return Score{units::radToDeg(rep.total.rms), units::radToDeg(rep.heading.rms),
                     units::radToDeg(rep.inclination.rms), units::radToDeg(rep.inclination.max)};
    };
    const estimation::ReferenceFrames frames =
        estimation::fitReferenceFrames(estimation::pairWithTruth(trial.truth, run.records, 0.0));
    const double fitted =
        scoreAgainst(estimation::correctedReference(trial.truth, frames)).inclination;
    if (diagnostics) {
        const auto floor = [&](const std::vector<estimation::AttitudeRecord>& truth,
                               bench::StillThresholds still) {
            return bench::referenceFloor(trial.samples, truth, run.records, gEkf.gravity, still);
        };
        diagnostics->counters = run.ekfCounters;
        diagnostics->rest = floor(trial.truth, bench::kAtRest);
        diagnostics->alignedRest = floor(trial.alignedTruth, bench::kAtRest);
        diagnostics->aligned = scoreAgainst(trial.alignedTruth);
    }
    Score s = scoreAgainst(trial.truth);
    s.inclinationFramesFitted = fitted;
    s.mountingDeg = quat::toRotationVector(frames.mounting) / units::kRadPerDeg;
    return s;
}

int usage() {
    std::fprintf(
        stderr,
        "usage: bench_real_data --data DIR [--filter ekf|madgwick|mahony] [--trial NAME]\n"
        "         [--set EKFPARAM=VALUE]... [--truth-shift S]\n"
        "  DIR holds NAME.csv (t,gx,gy,gz,ax,ay,az,mx,my,mz; body FRD) and NAME.truth.csv\n"
        "  (t,qw,qx,qy,qz; body FLU to a z-up world of arbitrary heading)\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::string dir, onlyTrial;
    std::vector<estimation::FilterKind> kinds = {estimation::FilterKind::Ekf,
                                                 estimation::FilterKind::Madgwick,
                                                 estimation::FilterKind::Mahony};
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--data" && i + 1 < argc) {
            dir = argv[++i];
        } else if (a == "--trial" && i + 1 < argc) {
            onlyTrial = argv[++i];
        } else if (a == "--truth-shift" && i + 1 < argc) {
            gTruthShiftS = std::strtod(argv[++i], nullptr);
        } else if (a == "--set" && i + 1 < argc) {
            if (!setParam(argv[++i])) return usage();
        } else if (a == "--filter" && i + 1 < argc) {
            const auto k = estimation::parseFilterKind(argv[++i]);
            if (!k) return usage();
            kinds = {*k};
        } else {
            return usage();
        }
    }
    if (dir.empty()) {
        std::printf("bench_real_data: no --data DIR given, nothing measured\n");
        return 0;
    }
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string n = entry.path().filename().string();
        if (n.size() > 4 && n.ends_with(".csv") && !n.ends_with(".truth.csv"))
            files.push_back(entry.path());
    }
    if (ec) {
        std::fprintf(stderr, "bench_real_data: %s: %s\n", dir.c_str(), ec.message().c_str());
        return 1;
    }
    std::sort(files.begin(), files.end());
    std::vector<Trial> trials;
    for (const auto& f : files) {
        if (!onlyTrial.empty() && f.stem().string() != onlyTrial) continue;
        Trial t;
        if (loadTrial(f, t)) trials.push_back(std::move(t));
    }
    if (trials.empty()) {
        std::fprintf(stderr, "bench_real_data: no NAME.csv with NAME.truth.csv in %s\n",
                     dir.c_str());
        return 1;
    }
    std::printf(
        "Real recordings in %s: %zu trials, heading-free (mean heading offset removed), whole "
        "run.\n"
        "RMS error in deg: total / heading / inclination (inclination max)\n\n",
        dir.c_str(), trials.size());
    std::printf("%-18s", "trial");
    for (auto k : kinds) std::printf(" | %-34s", estimation::filterName(k));
    std::printf(
        " | ekf recoveries, rest s | at rest: n, accel, ekf | aligned by: deg, rest accel, ekf "
        "incl | frames fitted: ekf incl, mounting x y z deg\n");
    std::vector<Score> sums(kinds.size());
    std::vector<double> worstIncl(kinds.size(), 0.0);
    EkfDiagnostics mean;
    double alignmentSum = 0;
    for (const auto& t : trials) {
        std::printf("%-18s", t.name.c_str());
        EkfDiagnostics d;
        for (std::size_t i = 0; i < kinds.size(); ++i) {
            const bool ekf = kinds[i] == estimation::FilterKind::Ekf;
            const Score s = score(t, kinds[i], ekf ? &d : nullptr);
            std::printf(" | %7.2f %7.2f %7.2f (%7.2f)", s.total, s.heading, s.inclination,
                        s.inclinationMax);
            sums[i].total += s.total;
            sums[i].heading += s.heading;
            sums[i].inclination += s.inclination;
            sums[i].inclinationFramesFitted += s.inclinationFramesFitted;
            if (ekf) d.frames = s;
            worstIncl[i] = std::max(worstIncl[i], s.inclination);
        }
        std::printf(" | %u, %.1f | %zu, %.2f, %.2f | %.2f, %.2f, %.2f | %.2f, %5.2f %5.2f %5.2f\n",
                    d.counters.recoveries, d.counters.restUpdates / 100.0, d.rest.samples,
                    d.rest.accelRmsDeg, d.rest.estimateRmsDeg, t.alignment.angleDeg,
                    d.alignedRest.accelRmsDeg, d.aligned.inclination,
                    d.frames.inclinationFramesFitted, d.frames.mountingDeg[0],
                    d.frames.mountingDeg[1], d.frames.mountingDeg[2]);
        mean.rest.accelRmsDeg += d.rest.accelRmsDeg;
        mean.rest.estimateRmsDeg += d.rest.estimateRmsDeg;
        mean.alignedRest.accelRmsDeg += d.alignedRest.accelRmsDeg;
        mean.aligned.inclination += d.aligned.inclination;
        alignmentSum += t.alignment.angleDeg;
    }
    const double n = double(trials.size());
    std::printf("%-18s", "mean");
    for (std::size_t i = 0; i < kinds.size(); ++i)
        std::printf(" | %7.2f %7.2f %7.2f          ", sums[i].total / n, sums[i].heading / n,
                    sums[i].inclination / n);
    std::printf("\n%-18s", "worst inclination");
    for (std::size_t i = 0; i < kinds.size(); ++i)
        std::printf(" | %23s%7.2f%4s", "", worstIncl[i], "");
    std::printf("\n");
    std::printf(
        "\nAt rest (|a| within %.2f m/s^2 of g, rate below %.2f rad/s), where gravity alone "
        "gives the vertical:\nthe accelerometer's vertical against the reference's, RMS, mean "
        "over the trials: %.2f deg; the EKF's\ntilt error on the same samples: %.2f deg. That is "
        "the reference's own tilt at rest, which every\nfilter's inclination figure above "
        "carries.\n",
        bench::kAtRest.accelMs2, bench::kAtRest.rateRadS, mean.rest.accelRmsDeg / n,
        mean.rest.estimateRmsDeg / n);
    std::printf(
        "\nDiagnostic, not the score: the reference turned by the one fixed rotation per trial "
        "that best\nfits its vertical to the accelerometer's at rest (mean %.2f deg; "
        "reference_floor.hpp). The\naccelerometer then disagrees with it by %.2f deg at rest, and "
        "the EKF's mean inclination RMSE\nover the whole run would be %.2f deg.\n",
        alignmentSum / n, mean.alignedRest.accelRmsDeg / n, mean.aligned.inclination / n);
    std::printf(
        "\nDiagnostic, not the score: the reference corrected by a fixed mounting (body axes) and "
        "world tilt\nfitted per trial to each filter's own estimate (reference_frames.hpp), mean "
        "inclination RMSE:");
    for (std::size_t i = 0; i < kinds.size(); ++i)
        std::printf("%s %s %.2f deg", i ? "," : "", estimation::filterName(kinds[i]),
                    sums[i].inclinationFramesFitted / n);
    std::printf(".\n");
    return 0;
}
