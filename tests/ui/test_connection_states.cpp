// The connection states in the toolbar and the status bar, as the pilot reads them, each through
// a real link: connecting, failed with the reason (refused, no such port), no data (a TCP peer
// that says nothing), connected, communication lost (the peer goes silent: no
// heartbeat for 3 s), reconnecting (the peer goes away). And what the instruments, the 3D view
// and the numbers show meanwhile: "no attitude yet" before the first attitude (never a level
// one), greyed "no data since HH:MM:SS" 1 s after the last one. The REC field only shows once
// the log file exists.
#include <gtest/gtest.h>

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>

#include "fake_vehicle_server.hpp"
#include "qt_app.hpp"
#include "qt_wait.hpp"
#include "ui/attitude_panel.hpp"
#include "ui/attitude_view_3d.hpp"
#include "ui/connection_toolbar.hpp"
#include "ui/link_status_bar.hpp"
#include "ui/log_settings.hpp"
#include "ui/main_window.hpp"
#include "ui/recording_controller.hpp"
#include "ui/screenshot.hpp"

using namespace imu;

namespace {

QString specOf(const test::FakeVehicleServer& peer) {
    return QStringLiteral("tcp:127.0.0.1:%1").arg(peer.port());
}

std::string toolbarText(const ui::MainWindow& w) {
    return w.connectionToolbar()->stateText().toStdString();
}

bool toolbarSays(const ui::MainWindow& w, const char* text, int timeoutMs) {
    return waitUntil([&] { return w.connectionToolbar()->stateText().contains(text); }, timeoutMs);
}

void expectNoAttitudeYet(const ui::MainWindow& w) {
    EXPECT_EQ(w.attitudePanel()->status().freshness, ui::AttitudeFreshness::None);
    EXPECT_EQ(w.attitudePanel()->rollText(), QStringLiteral("--")) << "never a level attitude";
    EXPECT_EQ(w.attitudePanel()->ageText(), QStringLiteral("No attitude received yet."));
    EXPECT_EQ(w.view3d()->status().freshness, ui::AttitudeFreshness::None);
    EXPECT_EQ(w.view3d()->bannerText(), QStringLiteral("no attitude yet"));
}

void saveShot(ui::MainWindow& w, const char* name) {
    const QString path = QStringLiteral(IMU_TEST_SCREENSHOT_DIR "/%1").arg(QLatin1String(name));
    QDir().mkpath(QFileInfo(path).absolutePath());
    QString error;
    EXPECT_TRUE(ui::saveScreenshot(&w, path, &error)) << error.toStdString();
}

void recordInto(ui::MainWindow& w, const QString& folder) {
    ui::LogSettings s = w.recording()->settings();
    s.folder = folder;
    w.recording()->setSettings(s);
    w.recording()->setEnabled(true);
}

}  // namespace

TEST(ConnectionStates, RefusedSaysSoAndShowsNoAttitude) {
    qtApp();
    QTemporaryDir dir;
    vehicle::Vehicle v;
    ui::MainWindow w(v, ui::linkSourceFactory());
    w.show();
    recordInto(w, dir.path());
    QString error;
    ASSERT_TRUE(w.connectTo(QStringLiteral("tcp:127.0.0.1:1"), &error)) << error.toStdString();
    EXPECT_TRUE(toolbarSays(w, "connecting", 0)) << "at once: " << toolbarText(w);
    ASSERT_TRUE(toolbarSays(w, "failed: connection refused", 3000)) << toolbarText(w);
    EXPECT_TRUE(toolbarSays(w, "retrying", 0));
    ASSERT_TRUE(waitUntil(
        [&] { return w.linkStatusBar()->messageText().contains("Connection refused"); }, 1000))
        << w.linkStatusBar()->messageText().toStdString();
    EXPECT_TRUE(w.linkStatusBar()->stateText().contains("failed"));
    expectNoAttitudeYet(w);
    // Armed, but no file yet: no REC.
    EXPECT_FALSE(w.recording()->status().created);
    EXPECT_FALSE(w.linkStatusBar()->recordingText().contains(QLatin1String("REC")))
        << w.linkStatusBar()->recordingText().toStdString();
    EXPECT_TRUE(QDir(dir.path()).entryList({QStringLiteral("*.tlog")}, QDir::Files).isEmpty());
    QTest::qWait(300);
    saveShot(w, "connection-failed.png");
    w.disconnectSource();
    EXPECT_TRUE(toolbarSays(w, "disconnected", 0)) << toolbarText(w);
}

TEST(ConnectionStates, MissingSerialPortIsNoSuchPort) {
    qtApp();
    vehicle::Vehicle v;
    ui::MainWindow w(v, ui::linkSourceFactory());
    w.show();
    ASSERT_TRUE(w.connectTo(QStringLiteral("serial:/dev/imustation-nonexistent:auto")));
    ASSERT_TRUE(toolbarSays(w, "failed: no such port", 3000)) << toolbarText(w);
    expectNoAttitudeYet(w);
}

TEST(ConnectionStates, PermissionDeniedAndBusyNameTheFix) {
    qtApp();
    // The words for the two serial failures the link layer reports (tests/link/test_link_failure
    // opens real ports as an unprivileged user to get them).
    vehicle::LinkHealth h;
    h.state = vehicle::LinkState::Failed;
    h.failure = link::LinkFailure::PermissionDenied;
    h.error =
        "cannot open /dev/ttyACM0: Permission denied. /dev/ttyACM0 belongs to group "
        "'dialout': add yourself with 'sudo usermod -aG dialout $USER', then log out and "
        "in again";
    const ui::LinkStateView denied =
        ui::describeLinkState(h, -1, QStringLiteral("serial:/dev/ttyACM0:auto"));
    EXPECT_EQ(denied.headline, QStringLiteral("failed: permission denied"));
    EXPECT_TRUE(denied.explanation.contains("sudo usermod -aG dialout $USER"));
    h.failure = link::LinkFailure::Busy;
    EXPECT_EQ(ui::describeLinkState(h, -1, QString()).headline,
              QStringLiteral("failed: device busy"));
}

TEST(ConnectionStates, PeerThatSaysNothingIsNoData) {
    qtApp();
    test::FakeVehicleServer peer;
    peer.setStreaming(false);  // accepts, never says a word
    vehicle::Vehicle v;
    ui::MainWindow w(v, ui::linkSourceFactory());
    w.show();
    ASSERT_TRUE(w.connectTo(specOf(peer)));
    ASSERT_TRUE(toolbarSays(w, "no data", 3000)) << toolbarText(w);
    EXPECT_TRUE(waitUntil(
        [&] { return w.linkStatusBar()->messageText().contains("waiting for the IMU"); }, 1000))
        << w.linkStatusBar()->messageText().toStdString();
    expectNoAttitudeYet(w);
}

TEST(ConnectionStates, ConnectedThenStaleThenCommunicationLostThenReconnecting) {
    qtApp();
    QTemporaryDir dir;
    test::FakeVehicleServer peer;
    vehicle::Vehicle v;
    ui::MainWindow w(v, ui::linkSourceFactory());
    w.show();
    recordInto(w, dir.path());
    ASSERT_TRUE(w.connectTo(specOf(peer)));
    ASSERT_TRUE(toolbarSays(w, "connected", 3000)) << toolbarText(w);
    ASSERT_TRUE(waitUntil(
        [&] { return w.attitudePanel()->status().freshness == ui::AttitudeFreshness::Live; },
        2000));
    EXPECT_EQ(w.attitudePanel()->rollText(), QStringLiteral("+0.0°"));
    EXPECT_FALSE(w.attitudePanel()->rollColor().isValid()) << "live numbers in the text colour";
    EXPECT_EQ(w.view3d()->status().freshness, ui::AttitudeFreshness::Live);
    EXPECT_TRUE(w.view3d()->bannerText().isEmpty());
    // Data came: the log exists, and REC says so.
    ASSERT_TRUE(waitUntil([&] { return w.recording()->status().created; }, 2000));
    EXPECT_TRUE(QFileInfo::exists(w.recording()->status().path));
    EXPECT_TRUE(waitUntil(
        [&] { return w.linkStatusBar()->recordingText().contains(QLatin1String("REC")); }, 1000));

    // The peer goes silent, the connection stays up.
    peer.setStreaming(false);
    const QRegularExpression since(QStringLiteral("^no data since \\d\\d:\\d\\d:\\d\\d$"));
    ASSERT_TRUE(waitUntil(
        [&] { return w.attitudePanel()->status().freshness == ui::AttitudeFreshness::Stale; },
        2500));
    EXPECT_TRUE(since.match(w.attitudePanel()->status().text).hasMatch())
        << w.attitudePanel()->status().text.toStdString();
    EXPECT_EQ(w.attitudePanel()->rollText(), QStringLiteral("+0.0°")) << "the last one, greyed";
    EXPECT_TRUE(w.attitudePanel()->rollColor().isValid());
    EXPECT_TRUE(w.attitudePanel()->ageText().startsWith(QLatin1String("Attitude stale: no data")));
    QTest::qWait(100);
    EXPECT_EQ(w.view3d()->status().freshness, ui::AttitudeFreshness::Stale);
    EXPECT_TRUE(since.match(w.view3d()->bannerText()).hasMatch())
        << w.view3d()->bannerText().toStdString();
    EXPECT_TRUE(toolbarSays(w, "connected", 0)) << "heartbeat 1 s old is still fine";
    ASSERT_TRUE(toolbarSays(w, "communication lost", 3500)) << toolbarText(w);
    EXPECT_TRUE(toolbarSays(w, "no heartbeat for", 0)) << toolbarText(w);
    EXPECT_TRUE(waitUntil(
        [&] { return w.linkStatusBar()->stateText().contains("communication lost"); }, 1000));
    QTest::qWait(300);
    saveShot(w, "connection-lost-stale.png");

    // The peer goes away: the link drops and is tried again, refused.
    peer.stop();
    ASSERT_TRUE(toolbarSays(w, "reconnecting", 3000)) << toolbarText(w);
    EXPECT_EQ(w.attitudePanel()->status().freshness, ui::AttitudeFreshness::Stale);
    w.disconnectSource();
}
