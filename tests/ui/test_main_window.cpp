// The main window on the synthetic source: the displayed attitude follows the stream, panels fill
// in, and a screenshot is written.
#include <gtest/gtest.h>

#include <unistd.h>  // environ
#include <QFileInfo>
#include <QImage>
#include <QTest>
#include <cmath>
#include <string>

#include "qt_app.hpp"
#include "qt_wait.hpp"
#include "ui/attitude_panel.hpp"
#include "ui/gps_panel.hpp"
#include "ui/main_window.hpp"
#include "ui/message_inspector.hpp"
#include "ui/parameter_editor.hpp"
#include "ui/screenshot.hpp"
#include "vehicle/synthetic_source.hpp"

using namespace imu;

namespace {

ui::SourceFactory syntheticFactory(bool gpsFix = true) {
    return [gpsFix](const std::string&, vehicle::Vehicle& v, std::string&) {
        vehicle::SyntheticSettings s;
        s.gpsFix = gpsFix;
        return std::make_unique<vehicle::SyntheticSource>(v, s);
    };
}

}  // namespace

TEST(MainWindow, DisplayedAttitudeFollowsTheStream) {
    qtApp();
    vehicle::Vehicle v;
    ui::MainWindow w(v, syntheticFactory());
    w.show();
    ASSERT_TRUE(w.connectTo(QStringLiteral("synthetic:100")));
    const ui::AttitudePanel* panel = w.attitudePanel();
    ASSERT_TRUE(waitUntil([&] { return panel->displayed().timeBootS > 0.5; }, 15000));

    double lastTime = -1;
    int changes = 0;
    double worst = 0;
    for (int i = 0; i < 20; ++i) {
        QTest::qWait(60);
        const ui::DisplayedAttitude d = panel->displayed();
        // What the panel shows is exactly the generator's attitude at the sample's time.
        const auto truth = quat::toEuler(vehicle::SyntheticSource::attitudeAt(d.timeBootS).q);
        worst = std::max({worst, std::abs(wrap180(d.rollDeg - truth.roll * 180 / M_PI)),
                          std::abs(wrap180(d.pitchDeg - truth.pitch * 180 / M_PI)),
                          std::abs(wrap180(d.yawDeg - truth.yaw * 180 / M_PI))});
        if (d.timeBootS > lastTime) ++changes;
        lastTime = d.timeBootS;
        // The label says the same number.
        EXPECT_NEAR(panel->rollText().remove(QChar(0xB0)).toDouble(), d.rollDeg, 0.051);
    }
    std::printf("displayed vs generated attitude: worst %.4f deg over 20 frames, %d new samples\n",
                worst, changes);
    EXPECT_LT(worst, 0.01);
    EXPECT_GE(changes, 15);  // it keeps moving at display rate
    const double lag = v.state().attitude().value.timeBootS - panel->displayed().timeBootS;
    EXPECT_LT(lag, 0.2) << "display lags the stream by " << lag << " s";
}

TEST(MainWindow, PanelsFillInAndScreenshotIsWritten) {
    qtApp();
    vehicle::Vehicle v;
    ui::MainWindow w(v, syntheticFactory());
    w.show();
    ASSERT_TRUE(w.connectTo(QStringLiteral("synthetic:100")));
    EXPECT_TRUE(waitUntil([&] { return w.parameterEditor()->rowCount() == 14; }, 15000))
        << w.parameterEditor()->progressText().toStdString();
    EXPECT_TRUE(
        waitUntil([&] { return w.gpsPanel()->fixText() == QLatin1String("3D fix"); }, 5000));
    EXPECT_TRUE(waitUntil([&] { return w.messageInspector()->messageCount() >= 6; }, 5000));
    QTest::qWait(2500);  // a few seconds of plot and a settled 3D view
    const QString path = QStringLiteral(IMU_TEST_SCREENSHOT_SYNTHETIC);
    QString error;
    ASSERT_TRUE(ui::saveScreenshot(&w, path, &error)) << error.toStdString();
    std::printf("screenshot: %s\n", qPrintable(path));
    const QImage image(path);
    ASSERT_FALSE(image.isNull());
    EXPECT_GE(image.width(), 800);
    // The 3D view in the middle is rendered (not black, not empty).
    const QColor centre = image.pixelColor(image.width() / 2, image.height() / 3);
    EXPECT_GT(centre.red() + centre.green() + centre.blue(), 60);
}

TEST(MainWindow, NoFixIsSaidPlainly) {
    qtApp();
    vehicle::Vehicle v;
    ui::MainWindow w(v, syntheticFactory(false));
    w.show();
    ASSERT_TRUE(w.connectTo(QStringLiteral("synthetic:100")));
    EXPECT_TRUE(waitUntil([&] { return w.gpsPanel()->fixText() == QLatin1String("NO FIX"); }, 5000))
        << w.gpsPanel()->fixText().toStdString();
}

// The window starts threads (the serial port watcher, the magnetic model's loader) that read the
// environment; the 3D view's renderer choice writes it. Written while they read it, a getenv in
// libserialport crashed (about 1 run in 60 of NoFixIsSaidPlainly on a loaded machine), so it is
// written once before any thread starts (qtApp() here, main() in imustation), and building a
// window writes nothing.
TEST(MainWindow, BuildingItLeavesTheEnvironmentAlone) {
    qtApp();
    EXPECT_FALSE(qEnvironmentVariableIsEmpty("QT3D_RENDERER"));
    char** const before = environ;
    const std::string renderer = qgetenv("QT3D_RENDERER").toStdString();
    {
        vehicle::Vehicle v;
        ui::MainWindow w(v, syntheticFactory());
        w.show();
        QTest::qWait(50);
    }
    EXPECT_EQ(environ, before);
    EXPECT_EQ(qgetenv("QT3D_RENDERER").toStdString(), renderer);
}

TEST(MainWindow, UnknownLinkSaysWhy) {
    qtApp();
    vehicle::Vehicle v;
    ui::MainWindow w(v, [](const std::string& spec, vehicle::Vehicle&, std::string& error) {
        error = "no such link: " + spec;
        return std::unique_ptr<vehicle::TelemetrySource>();
    });
    QString error;
    EXPECT_FALSE(w.connectTo(QStringLiteral("bogus:1"), &error));
    EXPECT_TRUE(error.contains(QLatin1String("bogus:1")));
}
