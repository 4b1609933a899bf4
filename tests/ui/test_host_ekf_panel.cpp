// The Host EKF dock against the real firmware (imu-sitl --motion ratetable): turned on, the
// translucent board appears, the host attitude follows the firmware's within 0.5 deg after 5 s,
// a noise setting applies at once and "Reset to firmware values" undoes it; the test writes the
// screenshot used in the README.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QImage>
#include <QTest>
#include <cmath>
#include <cstdio>

#include "qt_app.hpp"
#include "qt_wait.hpp"
#include "sitl_window.hpp"
#include "ui/attitude_view_3d.hpp"
#include "ui/host_ekf_panel.hpp"
#include "ui/main_window.hpp"
#include "ui/screenshot.hpp"
#include "ui/sitl_launcher.hpp"

using namespace imu;

namespace {

struct Watch {
    double worstDeg = 0;
    int samples = 0;
};

// Reads the panel's difference every display frame for `ms`.
Watch watch(const ui::HostEkfPanel& panel, int ms) {
    Watch w;
    for (int waited = 0; waited < ms; waited += 50) {
        QTest::qWait(50);
        if (const auto d = panel.estimator().status().differenceDeg) {
            w.worstDeg = std::max(w.worstDeg, *d);
            ++w.samples;
        }
    }
    return w;
}

}  // namespace

TEST(HostEkfPanel, FollowsTheFirmwareOnTheRateTableAndTakesNoiseChanges) {
#ifndef IMU_SITL_PATH
    GTEST_SKIP() << "imu-sitl is not part of this build";
#else
    test::SitlWindow demo;
    QString error;
    ASSERT_TRUE(demo.start(QStringLiteral(IMU_SITL_PATH), QStringLiteral("ratetable"), &error))
        << error.toStdString();
    vehicle::Vehicle& v = demo.vehicle;
    ui::MainWindow& w = demo.window;
    ui::SitlLauncher& sitl = demo.sitl;
    ASSERT_TRUE(waitUntil([&] { return v.state().attitude().received(); }, 15000))
        << "no attitude; imu-sitl said: " << sitl.output().toStdString();

    ui::HostEkfPanel* panel = w.hostEkfPanel();
    ASSERT_NE(panel, nullptr);
    auto* dock = w.findChild<QDockWidget*>(QStringLiteral("hostEkfDock"));
    ASSERT_NE(dock, nullptr);
    dock->raise();
    EXPECT_FALSE(panel->running());
    EXPECT_FALSE(w.view3d()->referenceVisible());
    panel->runBox()->click();
    EXPECT_TRUE(panel->running());
    EXPECT_TRUE(w.view3d()->referenceVisible()) << "the translucent board shows";

    ASSERT_TRUE(waitUntil([&] { return panel->estimator().status().compared > 0; }, 5000))
        << "no host attitude matched with the firmware's";
    QTest::qWait(5000);
    const Watch settled = watch(*panel, 3000);
    const auto& s = panel->estimator().status();
    std::printf(
        "ratetable: host vs firmware after 5 s worst %.5f deg over %d frames; last 10 s RMS %.5f "
        "max %.5f deg; %llu RAW_IMU, %llu lost, %llu matched; panel says '%s', host %s\n",
        settled.worstDeg, settled.samples, s.differenceRmsDeg, s.differenceMaxDeg,
        (unsigned long long)s.samples, (unsigned long long)s.lost, (unsigned long long)s.compared,
        qPrintable(panel->differenceText()), qPrintable(panel->hostText()));
    EXPECT_GE(settled.samples, 40);
    // Connected from imu-sitl's start, the host filter replays every sample the firmware's saw
    // (the vehicle keeps about 40 s) with its parameters: 0.00000 deg on every run. 0.5 deg over
    // the last 3 s is what a session joined later must reach as well.
    EXPECT_LT(settled.worstDeg, 0.5);
    EXPECT_LT(s.differenceRmsDeg, 0.5);
    EXPECT_TRUE(s.firmwareParameters) << "MAG_*/EKF_* taken from the firmware";
    EXPECT_EQ(s.lost, 0u);
    EXPECT_TRUE(panel->differenceText().endsWith(QChar(0xB0)))
        << panel->differenceText().toStdString();
    EXPECT_GT(v.series().size(hostekf::series::kHostDifference), 500u);

    // A noise change reaches the running estimator at once. That it changes the host's attitude
    // (and only that) is held by HostEstimator.NoiseChangesApplyWhileRunning, which runs two
    // estimators on the same samples: two windows of a live stream, as here, differ anyway.
    QDoubleSpinBox* gyro = panel->noiseBox(ui::HostEkfPanel::GyroNoise);
    const double firmwareGyro = gyro->value();
    gyro->setValue(firmwareGyro * 20);
    EXPECT_NEAR(panel->estimator().noise().gyroNoise, firmwareGyro * 20, 1e-9);
    EXPECT_TRUE(panel->estimator().status().noiseOverridden);
    const Watch tuned = watch(*panel, 3000);
    std::printf("gyro noise x20: host vs firmware worst %.5f deg (was %.5f)\n", tuned.worstDeg,
                settled.worstDeg);
    EXPECT_GE(tuned.samples, 40) << "the host kept running with the new noise";
    EXPECT_EQ(panel->estimator().status().restarts, 0u) << "the filter carried on";

    QTest::qWait(1000);
    const QString path = QStringLiteral(IMU_TEST_SCREENSHOT);
    ASSERT_TRUE(ui::saveScreenshot(&w, path, &error)) << error.toStdString();
    std::printf("screenshot: %s\n", qPrintable(path));
    EXPECT_FALSE(QImage(path).isNull());

    panel->resetToFirmware();
    EXPECT_FALSE(panel->estimator().status().noiseOverridden);
    EXPECT_DOUBLE_EQ(gyro->value(), firmwareGyro);
    EXPECT_NEAR(panel->estimator().noise().gyroNoise, firmwareGyro, 1e-9);

    panel->restartFilter();
    EXPECT_EQ(panel->estimator().status().restarts, 1u);
    panel->runBox()->click();
    EXPECT_FALSE(panel->running());
    EXPECT_FALSE(w.view3d()->referenceVisible());
    w.disconnectSource();
    sitl.stop();
#endif
}
