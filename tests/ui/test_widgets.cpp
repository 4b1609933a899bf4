// Single widgets: the plot panel, the 3D view (frames only on a change; its pixels are checked in
// test_view3d_pixels.cpp),
// the GPS panel's fix colour and the declination choice.
#include <gtest/gtest.h>

#include <QtWidgets/qtestsupport_widgets.h>
#include <QImage>
#include <QPixmap>
#include <QScreen>
#include <QTest>
#include <QWheelEvent>
#include <QWindow>
#include <cmath>

#include "math/euler.hpp"
#include "math/units.hpp"
#include "qt_app.hpp"
#include "qt_wait.hpp"
#include "ui/attitude_panel.hpp"
#include "ui/attitude_view_3d.hpp"
#include "ui/gps_panel.hpp"
#include "ui/plot_panel.hpp"
#include "vehicle/series_store.hpp"

using namespace imu;

namespace {

quat::Quat<double> yawBy(double rad) {
    return quat::fromEuler(0.0, 0.0, rad);
}

}  // namespace

TEST(PlotPanel, ReadsTheStoreAndPauses) {
    qtApp();
    vehicle::SeriesStore store(1000);
    for (int i = 0; i < 500; ++i) store.append("a.x", i * 0.01, std::sin(i * 0.01));
    ui::PlotPanel panel(store, QStringLiteral("u"), 1.0, {{QStringLiteral("X"), "a.x", Qt::red}});
    panel.resize(600, 300);
    panel.show();
    QTest::qWait(50);
    panel.refresh(5.0);
    EXPECT_GT(panel.pointsShown(), 100);
    EXPECT_LE(panel.pointsShown(), 1200);
    panel.setPaused(true);
    store.append("a.x", 5.1, 0);
    panel.refresh(5.1);  // paused: keeps what it shows
    EXPECT_GT(panel.pointsShown(), 100);
}

TEST(PlotPanel, ScrollingRedrawsTheCurvesOnly) {
    qtApp();
    vehicle::SeriesStore store(20000);
    ui::PlotPanel panel(store, QStringLiteral("u"), 1.0, {{QStringLiteral("X"), "a.x", Qt::red}});
    panel.resize(600, 300);
    panel.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
    double t = 0;
    const auto feed = [&](int frames) {
        for (int f = 0; f < frames; ++f) {
            for (int i = 0; i < 3; ++i, t += 0.01) store.append("a.x", t, std::sin(2 * t));
            panel.refresh(t);
            QTest::qWait(1);  // the queued replots run
        }
    };
    feed(100);  // the autoscale settles on the sine's range
    panel.resetReplotStats();
    feed(300);
    std::printf("PlotPanel: 300 refreshes, %lu curve-layer redraws, %lu full replots\n",
                panel.replots(), panel.fullReplots());
    EXPECT_GE(panel.replots(), 250u);
    EXPECT_LE(panel.fullReplots(), 5u);
}

namespace {

// Shows the view and waits for its first frames to be drawn.
void showUntilDrawn(ui::AttitudeView3D& view) {
    view.resize(480, 360);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    ASSERT_TRUE(waitUntil([&] { return view.framesRendered() > 0 && !view.framePending(); }, 10000))
        << "the view never drew its first frames";
}

}  // namespace

TEST(AttitudeView3D, DrawsOnlyWhenSomethingChanged) {
    qtApp();
    ui::AttitudeView3D view;
    view.setAttitude(yawBy(0));  // the first attitude shows the board
    ASSERT_NO_FATAL_FAILURE(showUntilDrawn(view));

    // Nothing changes: no frames at all (Qt3D's own loop would draw about 60 a second). A window
    // system event (a late Expose under load) asks for one frame each, and is not a change.
    const unsigned long idle0 = view.framesRendered();
    const unsigned long redraws0 = view.windowSystemRedraws();
    QTest::qWait(400);
    EXPECT_LE(view.framesRendered(), idle0 + (view.windowSystemRedraws() - redraws0));

    // A 0.01 deg turn is below kMinTurnRad: no scene update, no frame.
    const unsigned long updates0 = view.sceneUpdates();
    view.setAttitude(yawBy(units::degToRad(0.01)));
    EXPECT_EQ(view.sceneUpdates(), updates0);
    EXPECT_FALSE(view.framePending());

    // A 1 deg turn moves the board and draws it.
    view.setAttitude(yawBy(units::degToRad(1.0)));
    EXPECT_EQ(view.sceneUpdates(), updates0 + 1);
    EXPECT_TRUE(view.framePending());
    EXPECT_TRUE(waitUntil([&] { return !view.framePending(); }, 2000));
    EXPECT_GT(view.framesRendered(), idle0);
    const unsigned long after = view.framesRendered();
    const unsigned long redrawsAfter = view.windowSystemRedraws();
    QTest::qWait(200);
    EXPECT_LE(view.framesRendered(), after + (view.windowSystemRedraws() - redrawsAfter))
        << "frames kept coming after the change was drawn";
}

TEST(AttitudeView3D, CameraInputKeepsFramesComingForAMoment) {
    qtApp();
    ui::AttitudeView3D view;
    ASSERT_NO_FATAL_FAILURE(showUntilDrawn(view));
    QWindow* scene = nullptr;  // the Qt3D window inside the view's container
    for (QWindow* w : QGuiApplication::allWindows())
        if (w->surfaceType() == QSurface::OpenGLSurface && w->isExposed() && w->parent()) scene = w;
    ASSERT_NE(scene, nullptr);
    const unsigned long before = view.framesRendered();
    QWheelEvent wheel(QPointF(240, 180), scene->mapToGlobal(QPointF(240, 180)), QPoint(),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QGuiApplication::sendEvent(scene, &wheel);
    EXPECT_TRUE(view.framePending());
    QTest::qWait(250);  // within kInputLingerMs: still animating
    EXPECT_TRUE(view.framePending());
    EXPECT_TRUE(waitUntil([&] { return !view.framePending(); }, 2000));
    const unsigned long frames = view.framesRendered() - before;
    std::printf("3D view: %lu frames for one wheel step (%d ms of camera animation)\n", frames,
                ui::AttitudeView3D::kInputLingerMs);
    EXPECT_GE(frames, 5u);
}

TEST(AttitudeView3D, ReferenceBoardShowsAndHides) {
    qtApp();
    ui::AttitudeView3D view;
    ASSERT_NO_FATAL_FAILURE(showUntilDrawn(view));
    EXPECT_FALSE(view.referenceVisible());

    // Hidden, the reference follows without a scene update or a frame.
    const unsigned long updates0 = view.sceneUpdates();
    view.setReferenceAttitude(yawBy(units::degToRad(60)));
    EXPECT_EQ(view.sceneUpdates(), updates0);
    EXPECT_FALSE(view.framePending());

    view.setReferenceVisible(true);
    EXPECT_TRUE(view.referenceVisible());
    EXPECT_TRUE(view.framePending());
    EXPECT_TRUE(waitUntil([&] { return !view.framePending(); }, 2000));
    view.setReferenceVisible(false);
    EXPECT_FALSE(view.referenceVisible());
    EXPECT_TRUE(waitUntil([&] { return !view.framePending(); }, 2000));
}

TEST(GpsPanel, FixIsGreenAndALostFixRed) {
    qtApp();
    ui::GpsPanel panel;
    vehicle::VehicleSnapshot s;
    s.gps.updatedAt = 1;
    s.gps.value.fixType = 3;
    s.gps.value.latDeg = 48.8;
    s.gps.value.lonDeg = 2.3;
    s.lastFixAt = 1;
    s.lastFix = s.gps.value;
    for (int i = 0; i < 50; ++i) panel.refresh(s, 1 + i * 0.03, false);
    EXPECT_EQ(panel.fixText(), QStringLiteral("3D fix"));
    const QColor green = panel.fixColour();
    EXPECT_GT(green.green(), green.red());
    s.gps.value.fixType = 1;  // lost
    for (int i = 0; i < 50; ++i) panel.refresh(s, 3 + i * 0.03, false);
    EXPECT_GT(panel.fixColour().red(), panel.fixColour().green());
    EXPECT_EQ(panel.fixText(), QStringLiteral("NO FIX"));
}

TEST(ChooseDeclination, NonZeroMagDecWins) {
    const auto c = ui::chooseDeclination(2.5, units::degToRad(1.0));
    EXPECT_NEAR(c.rad, units::degToRad(2.5), 1e-12);
    EXPECT_TRUE(c.source.contains(QStringLiteral("MAG_DEC")));
}

TEST(ChooseDeclination, ZeroMagDecWithAFixUsesTheWmm) {
    const auto c = ui::chooseDeclination(0.0, units::degToRad(1.2));
    EXPECT_NEAR(c.rad, units::degToRad(1.2), 1e-12);
    EXPECT_TRUE(c.source.contains(QStringLiteral("WMM")));
    const auto noParam = ui::chooseDeclination(std::nullopt, units::degToRad(-3.0));
    EXPECT_NEAR(noParam.rad, units::degToRad(-3.0), 1e-12);
    EXPECT_TRUE(noParam.source.contains(QStringLiteral("WMM")));
}

TEST(ChooseDeclination, NoFixFallsBackToMagDec) {
    const auto zero = ui::chooseDeclination(0.0, std::nullopt);
    EXPECT_EQ(zero.rad, 0.0);
    EXPECT_TRUE(zero.source.contains(QStringLiteral("MAG_DEC")));
    const auto set = ui::chooseDeclination(-4.0, std::nullopt);
    EXPECT_NEAR(set.rad, units::degToRad(-4.0), 1e-12);
    const auto nothing = ui::chooseDeclination(std::nullopt, std::nullopt);
    EXPECT_TRUE(std::isnan(nothing.rad));
}
