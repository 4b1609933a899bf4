// The 3D view still draws the board, the turn and the reference board with frames driven by
// hand (Qt3D manual run mode), checked on the pixels the X server shows. Runs alone (SERIAL):
// another test's window on the same X server could cover this one.
#include <gtest/gtest.h>

#include <QImage>
#include <QPixmap>
#include <QScreen>
#include <QTest>
#include <QWindow>
#include <cmath>

#include "math/euler.hpp"
#include "math/units.hpp"
#include "qt_app.hpp"
#include "qt_wait.hpp"
#include "ui/attitude_view_3d.hpp"

using namespace imu;

namespace {

quat::Quat<double> yawBy(double rad) {
    return quat::fromEuler(0.0, 0.0, rad);
}

// The view as the X server shows it (Qt3D draws into a native child window: QWidget::grab
// would not see it).
QImage screenImage(QWidget& w) {
    QScreen* screen = w.screen();
    return screen ? screen->grabWindow(w.winId()).toImage().convertToFormat(QImage::Format_RGB32)
                  : QImage();
}

// Share of the pixels in the middle third that are not the clear colour (38, 46, 60).
double nonBackgroundShare(const QImage& image) {
    int other = 0, all = 0;
    for (int y = image.height() / 3; y < 2 * image.height() / 3; ++y)
        for (int x = image.width() / 3; x < 2 * image.width() / 3; ++x, ++all) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - 38) + std::abs(c.green() - 46) + std::abs(c.blue() - 60) > 24)
                ++other;
        }
    return all ? double(other) / all : 0;
}

double differingShare(const QImage& a, const QImage& b) {
    if (a.size() != b.size() || a.isNull()) return 1;
    int differ = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if (a.pixel(x, y) != b.pixel(x, y)) ++differ;
    return double(differ) / (a.width() * a.height());
}

bool onXcb() {
    return QGuiApplication::platformName() == QLatin1String("xcb");
}

}  // namespace

TEST(AttitudeView3D, ManualFramesStillDrawTheBoard) {
    qtApp();
    if (!onXcb())
        GTEST_SKIP() << "needs an X server to read the GL window back (run under xvfb-run)";
    ui::AttitudeView3D view;
    view.resize(480, 360);
    // The board shows from the first attitude received (before it: no board, "no attitude yet").
    EXPECT_EQ(view.bannerText(), QStringLiteral("no attitude yet"));
    view.setAttitude(quat::identity<double>());
    EXPECT_TRUE(view.bannerText().isEmpty());
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    ASSERT_TRUE(
        waitUntil([&] { return view.framesRendered() > 0 && !view.framePending(); }, 10000));
    QTest::qWait(100);
    const QImage level = screenImage(view);
    ASSERT_FALSE(level.isNull());
    const double share = nonBackgroundShare(level);
    std::printf("3D view: %.0f %% of the middle third is board, axes or grid\n", share * 100);
    EXPECT_GT(share, 0.10) << "the middle of the view is all background";

    // The board turned 90 deg in yaw: a manual frame shows it.
    view.setAttitude(yawBy(units::degToRad(90)));
    ASSERT_TRUE(waitUntil([&] { return !view.framePending(); }, 2000));
    QTest::qWait(100);
    const QImage turned = screenImage(view);
    const double moved = differingShare(level, turned);
    std::printf("3D view: %.0f %% of the pixels changed after a 90 deg yaw\n", moved * 100);
    EXPECT_GT(moved, 0.02);

    // The reference board (translucent magenta) shows when asked, and goes again.
    view.setReferenceAttitude(quat::identity<double>());
    view.setReferenceVisible(true);
    ASSERT_TRUE(waitUntil([&] { return !view.framePending(); }, 2000));
    QTest::qWait(100);
    const QImage withReference = screenImage(view);
    EXPECT_GT(differingShare(turned, withReference), 0.01);
    view.setReferenceVisible(false);
    ASSERT_TRUE(waitUntil([&] { return !view.framePending(); }, 2000));
    QTest::qWait(100);
    EXPECT_LT(differingShare(turned, screenImage(view)), 0.002);
}
