// The paper's min/max calibration (eq. 1-3): Table I, recovery of a diagonal distortion, spikes,
// overflow.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include "calibration/hmc5883l_scale.hpp"
#include "calibration/paper_minmax.hpp"
#include "calibration/robust_minmax.hpp"
#include "synthetic_mag.hpp"

namespace imu::calibration {
namespace {

using testing::Distortion;
using Vec3 = quat::Vec3<double>;

// Table I as printed (values in nT, max < min on every axis; decimal commas read as points).
AxisExtremes<double> tableOneExtremes() {
    AxisExtremes<double> e;
    e.max = Vec3(-3130, -2750, -2960);
    e.min = Vec3(3070, 3240, 3940);
    return e;
}
const Vec3 kTableOneScale(1.119, 1.15, 1);
const Vec3 kTableOneOffset(-3.33, -27.6, -51);

TEST(PaperTableOne, EquationsAsPrintedAgainstPrintedValues) {
    const AxisExtremes<double> e = tableOneExtremes();
    const Vec3 s = paperScale(e, PaperScaleForm::AsPrinted);
    const Vec3 sSym = paperScale(e, PaperScaleForm::Symmetric);
    const Vec3 b = paperOffset(e, s);
    const Vec3 bSym = paperOffset(e, sSym);
    std::printf("Table I      printed   eq.2/3 as printed   eq.2 symmetric S_x\n");
    const char* axis = "xyz";
    for (int i = 0; i < 3; ++i)
        std::printf("S_%c       %8.3f   %12.4f        %12.4f\n", axis[i], kTableOneScale[i], s[i],
                    sSym[i]);
    for (int i = 0; i < 3; ++i)
        std::printf("B_%c (nT)  %8.2f   %12.2f        %12.2f   (printed x10: %.1f)\n", axis[i],
                    kTableOneOffset[i], b[i], bSym[i], 10 * kTableOneOffset[i]);

    // What the equations as written give.
    EXPECT_DOUBLE_EQ(s[0], 1.0);                // both ratios < 1
    EXPECT_NEAR(s[1], 6900.0 / 5990.0, 1e-12);  // 1.1519
    EXPECT_DOUBLE_EQ(s[2], 1.0);
    EXPECT_NEAR(sSym[0], 6900.0 / 6200.0, 1e-12);       // 1.1129 with the corrected S_x
    EXPECT_NEAR(b[0], 30.0, 1e-9);                      // -(max + min) / 2 * S
    EXPECT_NEAR(b[1], -245.0 * 6900.0 / 5990.0, 1e-9);  // -282.2
    EXPECT_NEAR(b[2], -490.0, 1e-9);

    // Which printed values they reproduce: S_y (to the printed 3 digits) and S_z.
    EXPECT_NEAR(s[1], kTableOneScale[1], 0.005);
    EXPECT_DOUBLE_EQ(s[2], kTableOneScale[2]);
    // S_x is not reproduced as printed (1 vs 1.119); the symmetric form comes within 0.6 %.
    EXPECT_GT(std::abs(s[0] - kTableOneScale[0]), 0.1);
    EXPECT_NEAR(sSym[0], kTableOneScale[0], 0.007);
    EXPECT_NEAR(sSym[0], 1.113, 0.0005);  // the README's table
    EXPECT_NEAR(bSym[0], 33.4, 0.05);
    // No printed B is reproduced in nT; the magnitudes are a tenth of |eq. 3| (within 4 %, the
    // README) for the symmetric S, and B_x has the opposite sign.
    for (int i = 0; i < 3; ++i) EXPECT_GT(std::abs(b[i] - kTableOneOffset[i]), 20.0);
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(std::abs(bSym[i]) / 10, std::abs(kTableOneOffset[i]),
                    0.04 * std::abs(kTableOneOffset[i]));
    EXPECT_LT(bSym[0] * kTableOneOffset[0], 0.0);
    EXPECT_GT(bSym[1] * kTableOneOffset[1], 0.0);
    EXPECT_GT(bSym[2] * kTableOneOffset[2], 0.0);
}

TEST(PaperTableOne, SwappingMinAndMaxChangesNothing) {
    AxisExtremes<double> e = tableOneExtremes(), swapped;
    swapped.max = e.min;
    swapped.min = e.max;
    EXPECT_TRUE((paperScale(e) - paperScale(swapped)).norm() < 1e-12);
    EXPECT_TRUE((paperOffset(e, paperScale(e)) - paperOffset(swapped, paperScale(swapped))).norm() <
                1e-9);
}

// Feeds samples through the firmware's streaming path.
RobustMinMax<double> collect(const std::vector<Vec3>& raw, const std::vector<bool>& valid = {}) {
    RobustMinMax<double> mm;
    for (std::size_t i = 0; i < raw.size(); ++i) mm.add(raw[i], valid.empty() || valid[i]);
    mm.finish();
    return mm;
}

struct Expected {
    Vec3 scale, offset;
};
// Eq. 1 scales every axis to the largest range: S_i = max(A) / A_ii, B_i = -S_i b_i.
Expected paperTruth(const Distortion& d) {
    const Vec3 a = d.softIron.diagonal();
    Expected e;
    e.scale = Vec3::Constant(a.maxCoeff()).cwiseQuotient(a);
    e.offset = -e.scale.cwiseProduct(d.hardIron);
    return e;
}

// Returns the largest S error (relative) and B error (relative to F).
std::pair<double, double> expectRecovered(const std::optional<ScaleBias>& found,
                                          const Expected& truth, double fieldUt,
                                          const char* label) {
    EXPECT_TRUE(found) << label;
    if (!found) return {1.0, 1.0};
    const ScaleBias& c = *found;
    const Vec3 sErr = (c.scale - truth.scale).cwiseQuotient(truth.scale);
    const Vec3 bErr = (c.offset - truth.offset) / (fieldUt * truth.scale.maxCoeff());
    std::printf("%s: S = (%.4f %.4f %.4f) truth (%.4f %.4f %.4f), max S error %.3f %%\n", label,
                c.scale[0], c.scale[1], c.scale[2], truth.scale[0], truth.scale[1], truth.scale[2],
                100 * sErr.cwiseAbs().maxCoeff());
    std::printf("%s: B = (%.3f %.3f %.3f) truth (%.3f %.3f %.3f) uT, max B error %.3f %% of F\n",
                label, c.offset[0], c.offset[1], c.offset[2], truth.offset[0], truth.offset[1],
                truth.offset[2], 100 * bErr.cwiseAbs().maxCoeff());
    EXPECT_LT(sErr.cwiseAbs().maxCoeff(), 0.01) << label;
    EXPECT_LT(bErr.cwiseAbs().maxCoeff(), 0.01) << label;
    return {sErr.cwiseAbs().maxCoeff(), bErr.cwiseAbs().maxCoeff()};
}

constexpr double kField = 45.7;  // uT, Hanoi
constexpr double kNoise = 0.2;   // uT rms, HMC5883L (2 mG)

// Eq. 2 as printed gives S_x = ry / min(rx, rz): right when y has the largest range and x the
// smallest.
Distortion diagonalYLargest() {
    Distortion d;
    d.softIron = Vec3(0.93, 1.12, 1.04).asDiagonal();
    d.hardIron = Vec3(12, -7, 20);
    return d;
}

TEST(PaperMinMax, RecoversDiagonalScaleAndOffsetAtFullCoverage) {
    const Distortion d = diagonalYLargest();
    const auto raw = testing::distort(testing::spiralDirections(6000), kField, d, kNoise);
    const auto mm = collect(raw);
    EXPECT_EQ(mm.rejectedSpikes(), 0u);
    const auto [sErr, bErr] = expectRecovered(mm.calibration(PaperScaleForm::AsPrinted),
                                              paperTruth(d), kField, "eq.2 as printed, y largest");
    // The README's figures, at the precision printed: S within 0.26 %, B within 0.15 % of F.
    EXPECT_LT(sErr, 0.00265);
    EXPECT_LT(bErr, 0.00155);
    expectRecovered(mm.calibration(PaperScaleForm::Symmetric), paperTruth(d), kField,
                    "eq.2 symmetric, y largest");
}

TEST(PaperMinMax, AsPrintedScaleFailsWhenZHasTheLargestRange) {
    Distortion d;
    d.softIron = Vec3(0.95, 1.02, 1.10).asDiagonal();
    d.hardIron = Vec3(-5, 9, 3);
    const auto raw = testing::distort(testing::spiralDirections(6000), kField, d, kNoise);
    const auto mm = collect(raw);
    expectRecovered(mm.calibration(PaperScaleForm::Symmetric), paperTruth(d), kField,
                    "eq.2 symmetric, z largest");
    const auto printed = mm.calibration(PaperScaleForm::AsPrinted).value();
    const double truthSx = paperTruth(d).scale[0];
    std::printf("eq.2 as printed, z largest: S_x = %.4f, truth %.4f (ry/rx instead of rz/rx)\n",
                printed.scale[0], truthSx);
    EXPECT_GT(std::abs(printed.scale[0] - truthSx) / truthSx, 0.05);
}

TEST(PaperMinMax, SingleSpikeDoesNotMoveTheExtremes) {
    MinMaxCollector<double> c;
    for (int i = 0; i < 50; ++i) c.add(Vec3(std::sin(i * 0.2), std::cos(i * 0.2), 0.1 * i / 50));
    const AxisExtremes<double> before = c.extremes();
    c.add(Vec3(500, -500, 500));  // one wild sample, no filter in front
    for (int i = 50; i < 53; ++i) c.add(Vec3(std::sin(i * 0.2), std::cos(i * 0.2), 0.1));
    EXPECT_LT(c.extremes().max[0], 1.01);
    EXPECT_GT(c.extremes().min[1], -1.01);
    EXPECT_LE(c.extremes().max[2], 0.1 + 1e-12);
    EXPECT_GE(c.extremes().max[0], before.max[0]);
}

TEST(PaperMinMax, FivePercentSpikesAreRejected) {
    const Distortion d = diagonalYLargest();
    auto raw = testing::distort(testing::spiralDirections(6000), kField, d, kNoise);
    const auto spikes = testing::injectSpikes(raw, 0.05, kField);
    std::size_t injected = 0;
    for (bool s : spikes) injected += s;
    const auto mm = collect(raw);
    std::printf("spikes injected %zu, rejected %zu (%.1f %%)\n", injected, mm.rejectedSpikes(),
                100.0 * double(mm.rejectedSpikes()) / double(injected));
    EXPECT_EQ(mm.rejectedSpikes(), injected) << "the README: all rejected";
    expectRecovered(mm.calibration(PaperScaleForm::AsPrinted), paperTruth(d), kField,
                    "with 5 % spikes");
    // Without any screening the same data ruins plain min/max.
    AxisExtremes<double> plain;
    for (const auto& m : raw) {
        plain.max = plain.max.cwiseMax(m);
        plain.min = plain.min.cwiseMin(m);
    }
    const auto bad = paperCalibration(plain).value();
    std::printf("plain min/max with spikes: S = (%.3f %.3f %.3f)\n", bad.scale[0], bad.scale[1],
                bad.scale[2]);
}

TEST(PaperMinMax, OverflowSamplesAreIgnoredAndCounted) {
    const Distortion d = diagonalYLargest();
    auto raw = testing::distort(testing::spiralDirections(4000), kField, d, kNoise);
    std::vector<bool> valid(raw.size(), true);
    std::size_t flagged = 0;
    for (std::size_t i = 0; i < raw.size(); i += 37) {
        valid[i] = false;
        raw[i] = Vec3(-4096, -4096, -4096) *
                 gy85::hmc5883l::kMicroTeslaPerLsb<double>[1];  // whatever the value, flagged
        ++flagged;
    }
    const auto mm = collect(raw, valid);
    std::printf("overflow samples flagged %zu, counted %zu\n", flagged, mm.invalidSamples());
    EXPECT_EQ(mm.invalidSamples(), flagged);
    EXPECT_EQ(mm.acceptedSamples() + mm.rejectedSpikes() + mm.invalidSamples(), raw.size());
    expectRecovered(mm.calibration(), paperTruth(d), kField, "with overflow samples");
}

TEST(Hmc5883l, CountsToMicroTeslaAndOverflow) {
    Vec3 out(0, 0, 0);
    EXPECT_TRUE(hmc5883lCountsToMicroTesla(Vec3(1090, -545, 0), 1, out));
    EXPECT_NEAR(out[0], 100.0, 1e-12);
    EXPECT_NEAR(out[1], -50.0, 1e-12);
    EXPECT_FALSE(hmc5883lCountsToMicroTesla(Vec3(10, -4096, 3), 1, out));
    EXPECT_FALSE(hmc5883lCountsToMicroTesla(Vec3(10, 1, 3), 8, out));
    EXPECT_EQ(gy85::hmc5883l::lsbPerGauss(0), 1370);
    EXPECT_EQ(gy85::hmc5883l::lsbPerGauss(7), 230);
}

}  // namespace
}  // namespace imu::calibration
