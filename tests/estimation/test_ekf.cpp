// Behaviour of the 10-state EKF on synthetic data with known truth. Figures are printed.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "estimation/accuracy.hpp"
#include "estimation/ekf.hpp"
#include "math/euler.hpp"
#include "math/units.hpp"
#include "synthetic.hpp"

namespace {

using namespace imu;

double attitudeErrorDeg(const quat::Quat<double>& a, const quat::Quat<double>& b) {
    return quat::angleBetween(a, b) / units::kRadPerDeg;
}

// Steps an EKF with these parameters and the run's field as its reference through the run; the
// attitude error from 2 s on (settling), scored as compare does.
estimation::AccuracyReport scoreEkf(const test::SyntheticConfig& c, const test::SyntheticRun& run,
                                    const EkfParams<double>& p, Ekf<double>* out = nullptr) {
    Ekf<double> ekf(p);
    ekf.setMagneticReference(c.earthField);
    std::vector<estimation::AttitudeRecord> estimate;
    for (const auto& s : run.samples) {
        ekf.step(s);
        estimate.push_back({s.t, ekf.attitude()});
    }
    if (out) *out = ekf;
    return estimation::compareAttitudes(run.truth, estimate, 2.0);
}

quat::Vec3<double> wobble(double t) {
    return quat::Vec3<double>(0.3 * std::sin(0.7 * t), 0.25 * std::cos(0.5 * t),
                              0.4 * std::sin(0.3 * t + 1.0));
}

TEST(Ekf, InitialisesFromAccelAndMag) {
    test::SyntheticConfig c;
    c.initial = quat::fromEuler(0.4, -0.3, 2.0);
    c.durationS = 0.05;
    c.gyroNoise = c.accelNoise = c.magNoise = 0;
    const auto run = test::makeSynthetic(c);
    Ekf<double> ekf;
    ekf.setMagneticReference(c.earthField);
    ekf.step(run.samples.front());
    ASSERT_TRUE(ekf.initialised());
    const double err = attitudeErrorDeg(ekf.attitude(), c.initial);
    std::printf("TRIAD initial attitude error: %.2e deg\n", err);
    EXPECT_LT(err, 1e-6);
}

TEST(Ekf, WithoutReferenceNorthIsMagneticNorth) {
    test::SyntheticConfig c;
    c.durationS = 5;
    const auto run = test::makeSynthetic(c);
    Ekf<double> ekf;
    for (const auto& s : run.samples) ekf.step(s);
    const double declination = std::atan2(c.earthField[1], c.earthField[0]);
    // Truth yaw 0 relative to true north reads -declination relative to magnetic north.
    EXPECT_NEAR(ekf.euler().yaw, -declination, units::degToRad(0.3));
    const quat::Vec3<double> ref = ekf.magneticReference();
    EXPECT_NEAR(ref[1], 0.0, 1e-9);
    EXPECT_NEAR(ref.norm(), c.earthField.norm(), 0.1);
}

TEST(Ekf, ConvergesFrom90DegreesWrongAttitude) {
    test::SyntheticConfig c;
    c.initial = quat::fromEuler(0.2, 0.1, 0.5);
    c.durationS = 30;
    c.bodyRate = wobble;
    const auto run = test::makeSynthetic(c);
    for (const quat::Vec3<double>& axis :
         {quat::Vec3<double>(1, 0, 0), quat::Vec3<double>(0, 1, 0), quat::Vec3<double>(0, 0, 1)}) {
        EkfParams<double> p;
        p.initialAttitudeSigma = 0.7;  // we say we do not know the attitude
        Ekf<double> ekf(p);
        ekf.setMagneticReference(c.earthField);
        const quat::Quat<double> wrong =
            quat::multiply(c.initial, quat::fromRotationVector<double>(axis * units::degToRad(90)));
        ekf.initialise(wrong);
        double at5 = 0;
        for (std::size_t k = 0; k < run.samples.size(); ++k) {
            ekf.step(run.samples[k]);
            if (run.samples[k].t == 5.0) at5 = attitudeErrorDeg(ekf.attitude(), run.truth[k].q);
        }
        const double final = attitudeErrorDeg(ekf.attitude(), run.truth.back().q);
        std::printf("90 deg about (%g %g %g): error %.3f deg after 5 s, %.3f deg after 30 s\n",
                    axis[0], axis[1], axis[2], at5, final);
        EXPECT_LT(final, 0.5);
    }
}

TEST(Ekf, RecoversOneDegreePerSecondGyroBiasIn60sStatic) {
    test::SyntheticConfig c;
    c.initial = quat::fromEuler(0.1, -0.05, 1.0);
    c.durationS = 60;
    c.gyroBias = quat::Vec3<double>(1.0, -1.0, 1.0) * units::kRadPerDeg;
    const auto run = test::makeSynthetic(c);
    Ekf<double> ekf;
    ekf.setMagneticReference(c.earthField);
    for (const auto& s : run.samples) ekf.step(s);
    const quat::Vec3<double> err = (ekf.gyroBias() - c.gyroBias) / units::kRadPerDeg;
    std::printf("bias error after 60 s: %.4f %.4f %.4f deg/s\n", err[0], err[1], err[2]);
    EXPECT_LT(err.cwiseAbs().maxCoeff(), 0.05);
}

TEST(Ekf, FloatAndDoubleAgreeOn60sRun) {
    test::SyntheticConfig c;
    c.initial = quat::fromEuler(0.3, 0.2, -1.0);
    c.durationS = 60;
    c.bodyRate = wobble;
    c.gyroBias = quat::Vec3<double>(0.5, 0.2, -0.3) * units::kRadPerDeg;
    const auto run = test::makeSynthetic(c);
    Ekf<double> d;
    Ekf<float> f;
    d.setMagneticReference(c.earthField);
    f.setMagneticReference(c.earthField.cast<float>());
    double worst = 0;
    for (const auto& s : run.samples) {
        d.step(s);
        f.step(test::castSample<float>(s));
        const quat::Quat<double> qf = f.attitude().cast<double>();
        if (s.t > 1.0) worst = std::max(worst, attitudeErrorDeg(d.attitude(), qf));
    }
    std::printf("float vs double: largest attitude difference %.5f deg\n", worst);
    EXPECT_LT(worst, 0.01);
}

TEST(Ekf, CovarianceStaysSymmetricPositiveDefinite) {
    test::SyntheticConfig c;
    c.durationS = 600;
    c.bodyRate = wobble;
    const auto run = test::makeSynthetic(c);
    Ekf<double> ekf;
    ekf.setMagneticReference(c.earthField);
    double worstAsym = 0, smallestTangent = 1e9, mostNegative = 0;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
        ekf.step(run.samples[k]);
        if (k % 500 != 0 || !ekf.initialised()) continue;
        const auto& P = ekf.state().P;
        worstAsym = std::max(worstAsym, (P - P.transpose()).cwiseAbs().maxCoeff());
        Eigen::SelfAdjointEigenSolver<ekf::StateMatrix<double>> eig(P);
        mostNegative = std::min(mostNegative, eig.eigenvalues().minCoeff());
        // On the tangent space (everything but the norm direction along q) P must be PD.
        const quat::Quat<double> q = ekf.state().x.segment<4>(0);
        ekf::StateVector<double> qDir = ekf::StateVector<double>::Zero();
        qDir.segment<4>(0) = q.normalized();
        const ekf::StateMatrix<double> proj =
            ekf::StateMatrix<double>::Identity() - qDir * qDir.transpose();
        const ekf::StateMatrix<double> tangent = proj * P * proj + qDir * qDir.transpose();
        Eigen::SelfAdjointEigenSolver<ekf::StateMatrix<double>> eigT(tangent);
        smallestTangent = std::min(smallestTangent, eigT.eigenvalues().minCoeff());
        // Nothing along q.
        EXPECT_LT(std::abs(qDir.dot(P * qDir)), 1e-12);
    }
    std::printf("600 s: max asymmetry %.2e, min eigenvalue %.2e, min tangent eigenvalue %.2e\n",
                worstAsym, mostNegative, smallestTangent);
    EXPECT_EQ(worstAsym, 0.0);
    EXPECT_GT(mostNegative, -1e-15);
    EXPECT_GT(smallestTangent, 0.0);
}

TEST(Ekf, DeweightsAccelerometerUnderLinearAcceleration) {
    // 2 m/s^2 forward for 10 s: an undefended filter would pitch by ~11 deg.
    test::SyntheticConfig c;
    c.durationS = 30;
    c.linearAccel = [](double t) {
        return (t > 10 && t < 20) ? quat::Vec3<double>(2.0, 0, 0) : quat::Vec3<double>::Zero();
    };
    const auto run = test::makeSynthetic(c);
    Ekf<double> ekf;
    ekf.setMagneticReference(c.earthField);
    double worst = 0, minWeight = 1;
    bool gated = false;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
        ekf.step(run.samples[k]);
        if (run.samples[k].t > 2) {
            worst = std::max(worst, attitudeErrorDeg(ekf.attitude(), run.truth[k].q));
            minWeight =
                std::min(minWeight, ekf.status().accelWeight * ekf.status().accelInnovationWeight);
            gated = gated || ekf.status().accel == SensorVerdict::InnovationGate;
        }
    }
    std::printf(
        "linear acceleration 2 m/s^2 for 10 s: worst attitude error %.3f deg, accel "
        "weight down to %.4f\n",
        worst, minWeight);
    // Before issue 12's fix: 11 deg (the 5 s recovery timer locked onto the acceleration; with
    // no recovery the soft weighting alone still let it pull 6.3 deg).
    EXPECT_LT(worst, 2.0);
    EXPECT_TRUE(gated || minWeight < 0.05);
}

TEST(Ekf, RejectsMagnetometerDuringDisturbance) {
    test::SyntheticConfig c;
    c.durationS = 30;
    c.magDisturbance = [](double t) {
        return (t > 10 && t < 20) ? quat::Vec3<double>(0, 15.0, 15.0) : quat::Vec3<double>::Zero();
    };
    const auto run = test::makeSynthetic(c);
    Ekf<double> ekf;
    ekf.setMagneticReference(c.earthField);
    double worst = 0;
    bool sawRejection = false;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
        ekf.step(run.samples[k]);
        if (run.samples[k].t > 12 && run.samples[k].t < 18) {
            sawRejection = sawRejection || ekf.status().mag != SensorVerdict::Used;
            EXPECT_NE(ekf.status().mag, SensorVerdict::Used) << "t " << run.samples[k].t;
        }
        if (run.samples[k].t > 2)
            worst = std::max(worst, attitudeErrorDeg(ekf.attitude(), run.truth[k].q));
    }
    std::printf(
        "mag disturbance 21 uT for 10 s: worst attitude error %.3f deg, %u rejected, "
        "last verdict %s\n",
        worst, ekf.status().counters.magRejected, toString(ekf.status().mag));
    EXPECT_TRUE(sawRejection);
    EXPECT_EQ(ekf.status().mag, SensorVerdict::Used);  // back after the disturbance
    EXPECT_LT(worst, 1.0);
}

// Started next to iron, a learned reference holds the iron's field: once the board leaves it,
// strength and dip refuse every reading. Kept (magRelearnS 0), the heading ran on the gyro alone,
// and the gyro's bias drifting as it warms up (0.3 deg/s over 30 s here; the ITG-3205's offset
// moves by tens of deg/s over its temperature range) turned it for good. Learned again after
// magRelearnS, the heading stays where the start put it (north = the disturbed field's).
TEST(Ekf, AReferenceLearnedNextToIronIsLearnedAgainOnceTheBoardLeavesIt) {
    test::SyntheticConfig c;
    c.durationS = 120;
    // Turning about the vertical, as a vehicle does: nothing but the field sees the z bias.
    c.bodyRate = [](double t) { return quat::Vec3<double>(0, 0, 0.3 * std::sin(0.5 * t)); };
    c.gyroBias = quat::Vec3<double>(0.002, -0.003, 0.01);
    c.magDisturbance = [](double t) {
        return t < 5 ? quat::Vec3<double>(0, 15.0, 15.0) : quat::Vec3<double>::Zero();
    };
    auto run = test::makeSynthetic(c);
    for (auto& s : run.samples) s.gyro[2] += 0.005 * std::clamp((s.t - 30) / 30, 0.0, 1.0);
    struct Figures {
        double headingSpreadDeg = 0;  // max - min of the heading error from 10 s on
        std::uint32_t relearns = 0;
        SensorVerdict lastMag = SensorVerdict::NotPresent;
    };
    auto runWith = [&](double relearnS) {
        EkfParams<double> p;
        p.magRelearnS = relearnS;
        Ekf<double> ekf(p);
        double lo = 1e9, hi = -1e9;
        for (std::size_t k = 0; k < run.samples.size(); ++k) {
            ekf.step(run.samples[k]);
            if (run.samples[k].t < 10) continue;
            const auto e = quat::multiply(ekf.attitude(), quat::conjugate(run.truth[k].q));
            const double yaw = quat::toEuler(e).yaw / units::kRadPerDeg;
            lo = std::min(lo, yaw);
            hi = std::max(hi, yaw);
        }
        return Figures{hi - lo, ekf.status().counters.referenceRelearns, ekf.status().mag};
    };
    const Figures kept = runWith(0);
    const Figures relearnt = runWith(EkfParams<double>{}.magRelearnS);
    std::printf(
        "started next to iron (21 uT for 5 s), 120 s of motion: heading error spread %.2f deg "
        "with the relearn (%u relearns, last verdict %s), %.2f deg without (last verdict %s)\n",
        relearnt.headingSpreadDeg, relearnt.relearns, toString(relearnt.lastMag),
        kept.headingSpreadDeg, toString(kept.lastMag));
    EXPECT_EQ(relearnt.relearns, 1u);
    EXPECT_EQ(relearnt.lastMag, SensorVerdict::Used);
    EXPECT_LT(relearnt.headingSpreadDeg, 1.0);  // the README's figures
    EXPECT_NE(kept.lastMag, SensorVerdict::Used);
    EXPECT_GT(kept.headingSpreadDeg, 20.0);

    // A configured reference (the WMM's field) is never relearned: a field that refuses it is
    // the disturbance, however long it lasts.
    Ekf<double> configured;
    configured.setMagneticReference(c.earthField + quat::Vec3<double>(0, 15.0, 15.0));
    for (const auto& s : run.samples) configured.step(s);
    EXPECT_EQ(configured.status().counters.referenceRelearns, 0u);
    EXPECT_NE(configured.status().mag, SensorVerdict::Used);
}

// EkfParams::accelFilterDriftLimit. A gyro not zeroed at power-up (a turn-on bias of 40 deg/s on
// the tilt axes, the ITG-3205's limit) on a board that turns slowly and never rests: the
// accelerometer's low-pass runs in a strapdown frame integrated from that gyro, so over its
// window the frame turns with the attitude's own drift and the filtered vector agrees with the
// wrong tilt. The window is shortened while the bias is uncertain. (With a 3 s window and no
// bias coupling, 4 deg/s was enough: 13.8 deg without the limit. The coupling handles that one,
// not a bias this far outside its linear model.)
TEST(Ekf, AnUnzeroedGyroDoesNotTiltTheFilteredAccelerometerWithTheAttitude) {
    test::SyntheticConfig c;
    c.durationS = 60;
    c.bodyRate = [](double t) { return quat::Vec3<double>(0, 0, 0.2 * std::sin(0.3 * t)); };
    c.gyroBias = quat::Vec3<double>(40.0, -40.0, 10.0) * units::kRadPerDeg;
    const auto run = test::makeSynthetic(c);
    struct Figures {
        double maxInclinationDeg = 0;  // from 2 s on (settling)
        double rmsInclinationDeg = 0;
        double biasErrorDegS = 0;  // largest axis at the end
    };
    auto runWith = [&](double driftLimit) {
        EkfParams<double> p;
        p.accelFilterDriftLimit = driftLimit;
        Ekf<double> ekf;
        const auto report = scoreEkf(c, run, p, &ekf);
        Figures f;
        f.maxInclinationDeg = units::radToDeg(report.inclination.max);
        f.rmsInclinationDeg = units::radToDeg(report.inclination.rms);
        f.biasErrorDegS = ((ekf.gyroBias() - c.gyroBias) / units::kRadPerDeg).cwiseAbs().maxCoeff();
        return f;
    };
    const Figures limited = runWith(EkfParams<double>{}.accelFilterDriftLimit);
    const Figures unlimited = runWith(0);
    std::printf(
        "turn-on bias 40 deg/s, 60 s of slow turning: inclination max / RMS %.2f / %.2f deg, bias "
        "error %.3f deg/s with the drift limit; %.2f / %.2f deg, %.3f deg/s without\n",
        limited.maxInclinationDeg, limited.rmsInclinationDeg, limited.biasErrorDegS,
        unlimited.maxInclinationDeg, unlimited.rmsInclinationDeg, unlimited.biasErrorDegS);
    EXPECT_LT(limited.maxInclinationDeg, 0.5);    // 0.08
    EXPECT_GT(unlimited.maxInclinationDeg, 1.0);  // 1.74: the failure it prevents
}

// Shaken along north for 30 s while turning slowly. The readings come near g each time the
// shake's acceleration crosses zero, which is where the low-pass's residue (about A / (w tau),
// alternately on either side) peaks, and the de-weighting by each reading's own deviation lets
// just those through. A second rule that also de-weighted by the window's RMS deviation (removed
// in session 13) halved the tilt at 1 g but made the innovation weighting pick one side of that
// residue at 2-3 g: 5.2 and 6.7 deg at 1 Hz, against 1.7 and 1.8 without it.
TEST(Ekf, ShakingStaysUnderFiveDegrees) {
    auto maxInclinationDeg = [](double amplitude, double hz) {
        test::SyntheticConfig c;
        c.durationS = 50;
        c.bodyRate = [](double t) { return quat::Vec3<double>(0, 0, 0.2 * std::sin(0.3 * t)); };
        c.linearAccel = [amplitude, hz](double t) {
            return t > 10 && t < 40
                       ? quat::Vec3<double>(amplitude * std::sin(2 * M_PI * hz * t), 0, 0)
                       : quat::Vec3<double>::Zero();
        };
        const auto run = test::makeSynthetic(c);
        const double deg = units::radToDeg(scoreEkf(c, run, EkfParams<double>{}).inclination.max);
        std::printf("shaken %.0f m/s^2 at %.0f Hz for 30 s: inclination max %.2f deg\n", amplitude,
                    hz, deg);
        return deg;
    };
    const double readmeDeg[2][3] = {{1.1, 1.8, 1.9}, {1.3, 1.6, 1.9}};  // 1 and 2 Hz; 1, 2, 3 g
    for (int f = 0; f < 2; ++f)
        for (int g = 0; g < 3; ++g) {
            const double deg = maxInclinationDeg(10.0 * (g + 1), f + 1.0);
            EXPECT_LT(deg, 5.0) << g + 1 << " g, " << f + 1 << " Hz";
            EXPECT_NEAR(deg, readmeDeg[f][g], 0.05) << g + 1 << " g, " << f + 1 << " Hz";
        }
}

TEST(Ekf, HandlesBadTimeSteps) {
    test::SyntheticConfig c;
    c.durationS = 20;
    auto run = test::makeSynthetic(c);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    run.samples[300].t = nan;
    run.samples[600].t = run.samples[599].t - 5.0;                                     // backwards
    for (std::size_t k = 601; k < run.samples.size(); ++k) run.samples[k].t += 100.0;  // gap
    run.samples[900].gyro[0] = nan;
    run.samples[901].accel[1] = std::numeric_limits<double>::infinity();
    run.samples[902].mag[2] = nan;
    Ekf<double> ekf;
    ekf.setMagneticReference(c.earthField);
    for (const auto& s : run.samples) ekf.step(s);
    const auto& n = ekf.status().counters;
    std::printf("bad time %u, negative dt %u, long dt %u, non-finite %u\n", n.badTime, n.negativeDt,
                n.longDt, n.nonFinite);
    EXPECT_EQ(n.badTime, 1u);
    EXPECT_EQ(n.negativeDt, 1u);
    EXPECT_GE(n.longDt, 1u);
    EXPECT_EQ(n.nonFinite, 3u);
    EXPECT_TRUE(ekf.state().x.allFinite());
    EXPECT_LT(attitudeErrorDeg(ekf.attitude(), run.truth.back().q), 0.5);
    EXPECT_FALSE(ekf.predict(-0.01));
    EXPECT_FALSE(ekf.predict(nan));
    EXPECT_TRUE(ekf.predict(0.0));
}

TEST(Ekf, StateCanBeSavedRestoredAndCompared) {
    test::SyntheticConfig c;
    c.durationS = 4;
    c.bodyRate = wobble;
    const auto run = test::makeSynthetic(c);
    Ekf<double> a;
    for (std::size_t k = 0; k < 200; ++k) a.step(run.samples[k]);
    const EkfState<double> saved = a.state();
    Ekf<double> b;
    b.setState(saved);
    EXPECT_TRUE(b.state() == a.state());
    for (std::size_t k = 200; k < run.samples.size(); ++k) {
        a.step(run.samples[k]);
        b.step(run.samples[k]);
    }
    EXPECT_TRUE(b.state() == a.state());
    EXPECT_FALSE(b.state() == saved);
}

// The comparison covers the whole state, the time step and the outlier and rest timers too.
TEST(Ekf, StateComparisonSeesTheTimersToo) {
    const EkfState<double> s;
    auto differs = [&](auto change) {
        EkfState<double> t = s;
        change(t);
        return !(t == s);
    };
    EXPECT_TRUE(s == EkfState<double>{});
    EXPECT_TRUE(differs([](EkfState<double>& t) { t.lastDt = 0.01; }));
    EXPECT_TRUE(differs([](EkfState<double>& t) { t.magOutlierTime = 0.5; }));
    EXPECT_TRUE(differs([](EkfState<double>& t) { t.restTime = 1.0; }));
    EXPECT_TRUE(differs([](EkfState<double>& t) { t.accelFilter.addTime(0.02); }));
    EXPECT_TRUE(differs([](EkfState<double>& t) { t.P(3, 7) = 1e-9; }));
    EXPECT_TRUE(differs([](EkfState<double>& t) { t.initChecksLeft = 2; }));
}

TEST(Ekf, StaticAccuracyOnSyntheticGy85) {
    test::SyntheticConfig c;
    c.initial = quat::fromEuler(0.05, -0.1, 0.7);
    c.durationS = 60;
    c.gyroBias = quat::Vec3<double>(2.0, -1.5, 1.0) * units::kRadPerDeg;
    const auto run = test::makeSynthetic(c);
    estimation::RunOptions o;
    o.magneticReference = c.earthField;
    const auto est = estimation::runFilter(run.samples, o);
    const auto rep = estimation::compareAttitudes(run.truth, est.records, 20.0);
    std::printf("%s", estimation::formatAccuracyTable({{"ekf static synthetic", rep}}).c_str());
    EXPECT_LT(units::radToDeg(rep.roll.rms), 0.1);
    EXPECT_LT(units::radToDeg(rep.pitch.rms), 0.1);
    EXPECT_LT(units::radToDeg(rep.yaw.rms), 0.3);
}

// Paper eq. (7) against the quaternion kinematics: Euler angles from integrating q_dot agree
// with integrating the Euler angle rates.
TEST(Ekf, PaperEquation7MatchesQuaternionKinematics) {
    Euler<double> e{0.2, -0.4, 0.9};
    quat::Quat<double> q = quat::fromEuler(e);
    const double dt = 1e-4;
    for (int k = 0; k < 20000; ++k) {
        const double t = k * dt;
        const quat::Vec3<double> w = wobble(t + dt / 2);
        const Euler<double> mid{e.roll, e.pitch, e.yaw};
        // Midpoint integration of eq. (7).
        const quat::Vec3<double> r1 = eulerRates(mid, w);
        const Euler<double> half{e.roll + r1[0] * dt / 2, e.pitch + r1[1] * dt / 2,
                                 e.yaw + r1[2] * dt / 2};
        const quat::Vec3<double> r2 = eulerRates(half, w);
        e.roll += r2[0] * dt;
        e.pitch += r2[1] * dt;
        e.yaw += r2[2] * dt;
        q = quat::multiply(q, quat::fromRotationVector<double>(w * dt));
    }
    const Euler<double> fromQ = quat::toEuler(q);
    EXPECT_NEAR(wrapPi(fromQ.roll - e.roll), 0.0, 1e-6);
    EXPECT_NEAR(fromQ.pitch - e.pitch, 0.0, 1e-6);
    EXPECT_NEAR(wrapPi(fromQ.yaw - e.yaw), 0.0, 1e-6);
}

}  // namespace
