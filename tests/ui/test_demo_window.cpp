// The window in demo mode against the real firmware: imu-sitl is started as a child, the window
// connects over TCP, the displayed attitude follows the stream sample by sample, the parameters
// and messages fill in, MAG_DEC (degrees) turns magnetic yaw into true heading, and the test
// writes the screenshot used in the README.
#include <gtest/gtest.h>

#include <QImage>
#include <QTest>
#include <cmath>

#include "math/units.hpp"
#include "qt_app.hpp"
#include "qt_wait.hpp"
#include "sitl_window.hpp"
#include "ui/attitude_panel.hpp"
#include "ui/gps_panel.hpp"
#include "ui/main_window.hpp"
#include "ui/message_inspector.hpp"
#include "ui/parameter_editor.hpp"
#include "ui/screenshot.hpp"
#include "ui/sitl_launcher.hpp"
#include "vehicle/clock.hpp"

using namespace imu;

namespace {}  // namespace

TEST(DemoWindow, ShowsTheFirmwareAndFollowsTheStream) {
#ifndef IMU_SITL_PATH
    GTEST_SKIP() << "imu-sitl is not part of this build";
#else
    test::SitlWindow demo;
    QString error;
    ASSERT_TRUE(demo.start(QStringLiteral(IMU_SITL_PATH), QStringLiteral("tumble"), &error))
        << error.toStdString();
    vehicle::Vehicle& v = demo.vehicle;
    ui::MainWindow& w = demo.window;
    ui::SitlLauncher& sitl = demo.sitl;
    ASSERT_TRUE(sitl.spec().startsWith(QLatin1String("tcp:")));

    const ui::AttitudePanel* panel = w.attitudePanel();
    ASSERT_TRUE(waitUntil([&] { return panel->displayed().timeBootS > 1.0; }, 15000))
        << "no attitude shown; imu-sitl said: " << sitl.output().toStdString();

    double lastTime = -1, worst = 0, rollMin = 1e9, rollMax = -1e9;
    int changes = 0, checked = 0;
    for (int i = 0; i < 25; ++i) {
        QTest::qWait(60);
        const ui::DisplayedAttitude d = panel->displayed();
        // What the panel shows is the attitude that arrived with that time_boot_ms.
        const auto arrived = v.state().attitudeAt(d.timeBootS);
        if (arrived) {
            ++checked;
            worst = std::max({worst,
                              std::abs(wrap180(d.rollDeg - units::radToDeg(arrived->euler.roll))),
                              std::abs(wrap180(d.pitchDeg - units::radToDeg(arrived->euler.pitch))),
                              std::abs(wrap180(d.yawDeg - units::radToDeg(arrived->euler.yaw)))});
        }
        if (d.timeBootS > lastTime) ++changes;
        lastTime = d.timeBootS;
        rollMin = std::min(rollMin, d.rollDeg);
        rollMax = std::max(rollMax, d.rollDeg);
        EXPECT_NEAR(panel->rollText().remove(QChar(0xB0)).toDouble(), d.rollDeg, 0.051);
    }
    const double lag = v.state().attitude().value.timeBootS - panel->displayed().timeBootS;
    std::printf(
        "demo: displayed vs arrived attitude worst %.4f deg over %d frames, %d new samples, "
        "roll range %.1f deg, display lag %.3f s\n",
        worst, checked, changes, rollMax - rollMin, lag);
    EXPECT_GE(checked, 20);
    EXPECT_LT(worst, 0.01);
    EXPECT_GE(changes, 18);
    EXPECT_GT(rollMax - rollMin, 2.0) << "the tumbling board moves";
    EXPECT_LT(lag, 0.2);

    EXPECT_TRUE(waitUntil([&] { return w.parameterEditor()->rowCount() == 21; }, 15000))
        << w.parameterEditor()->progressText().toStdString();
    EXPECT_TRUE(waitUntil([&] { return w.messageInspector()->messageCount() >= 7; }, 5000))
        << w.messageInspector()->messageCount();

    // MAG_DEC is in degrees: 2.5 makes true heading = magnetic yaw + 2.5 deg.
    v.setParameter("MAG_DEC", 2.5f, 9, vehicle::monotonicSeconds());
    EXPECT_TRUE(waitUntil(
        [&] {
            const auto d = panel->displayed();
            return std::abs(wrap180(d.trueHeadingDeg - d.yawDeg - 2.5)) < 0.05;
        },
        5000))
        << "true " << panel->displayed().trueHeadingDeg << " magnetic "
        << panel->displayed().yawDeg;

    waitUntil([&] { return w.gpsPanel()->fixText() == QLatin1String("3D fix"); }, 8000);
    std::printf("demo: GPS panel says '%s'\n", qPrintable(w.gpsPanel()->fixText()));
    QTest::qWait(2000);  // a few seconds of plot
    const QString path = QStringLiteral(IMU_TEST_SCREENSHOT);
    ASSERT_TRUE(ui::saveScreenshot(&w, path, &error)) << error.toStdString();
    std::printf("screenshot: %s\n", qPrintable(path));
    const QImage image(path);
    ASSERT_FALSE(image.isNull());
    EXPECT_GE(image.width(), 800);
    w.disconnectSource();
    sitl.stop();
    EXPECT_FALSE(sitl.running());
#endif
}
