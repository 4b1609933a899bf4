// The connection states in the toolbar and the status bar, as the pilot reads them, each through
// a real link: connecting, failed with the reason (refused, no such port), no data (a TCP peer
// that accepts and says nothing), connected, communication lost (the peer goes silent: no
// heartbeat for 3 s), reconnecting (the peer goes away). And what the instruments, the 3D view
// and the numbers show meanwhile: "no attitude yet" before the first attitude (never a level
// one), greyed "no data since HH:MM:SS" 1 s after the last one. The REC field only shows once
// the log file exists.
#include <gtest/gtest.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <atomic>
#include <thread>

#include "protocol/encoder.hpp"
#include "protocol/msg_attitude.hpp"
#include "protocol/msg_system.hpp"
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

// A TCP peer on the loopback: listening (a connect completes from the kernel's backlog even
// before accept), then, once accepted, sending what it is told to, or nothing.
class TcpPeer {
  public:
    TcpPeer() {
        listen_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        ::bind(listen_, reinterpret_cast<sockaddr*>(&a), sizeof a);
        ::listen(listen_, 4);
        socklen_t len = sizeof a;
        ::getsockname(listen_, reinterpret_cast<sockaddr*>(&a), &len);
        port_ = ntohs(a.sin_port);
    }
    ~TcpPeer() { close(); }
    QString spec() const { return QStringLiteral("tcp:127.0.0.1:%1").arg(port_); }

    // Accepts the ground station and sends HEARTBEAT + ATTITUDE (roll 20 deg) at 20 Hz while
    // `streaming` is set.
    void serve() {
        thread_ = std::thread([this] {
            client_ = ::accept(listen_, nullptr, nullptr);
            mavlink::Encoder encoder(1, 1);
            for (std::uint32_t t = 0; !stop_; t += 50) {
                if (streaming_) {
                    std::uint8_t frame[mavlink::kMaxFrameLength];
                    mavlink::msg::Heartbeat hb;
                    hb.type = 18;  // MAV_TYPE_ONBOARD_CONTROLLER
                    std::size_t n = encoder.encode(hb, frame);
                    (void)!::send(client_, frame, n, MSG_NOSIGNAL);
                    mavlink::msg::Attitude att;
                    att.timeBootMs = t;
                    att.roll = 20.0f * float(M_PI) / 180;
                    n = encoder.encode(att, frame);
                    (void)!::send(client_, frame, n, MSG_NOSIGNAL);
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(50));
            }
        });
    }
    void setStreaming(bool on) { streaming_ = on; }
    void close() {
        stop_ = true;
        if (thread_.joinable()) thread_.join();
        if (client_ >= 0) ::close(client_);
        if (listen_ >= 0) ::close(listen_);
        client_ = listen_ = -1;
    }

  private:
    int listen_ = -1;
    int client_ = -1;
    int port_ = 0;
    std::atomic<bool> stop_{false};
    std::atomic<bool> streaming_{true};
    std::thread thread_;
};

std::string toolbarText(const ui::MainWindow& w) {
    return w.connectionToolbar()->stateText().toStdString();
}

bool toolbarSays(const ui::MainWindow& w, const char* text, int timeoutMs) {
    return waitUntil([&] { return w.connectionToolbar()->stateText().contains(text); },
                     timeoutMs);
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
    h.error = "cannot open /dev/ttyACM0: Permission denied. /dev/ttyACM0 belongs to group "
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
    TcpPeer peer;  // listening, never accepting, never sending
    vehicle::Vehicle v;
    ui::MainWindow w(v, ui::linkSourceFactory());
    w.show();
    ASSERT_TRUE(w.connectTo(peer.spec()));
    ASSERT_TRUE(toolbarSays(w, "no data", 3000)) << toolbarText(w);
    EXPECT_TRUE(waitUntil(
        [&] { return w.linkStatusBar()->messageText().contains("waiting for the IMU"); }, 1000))
        << w.linkStatusBar()->messageText().toStdString();
    expectNoAttitudeYet(w);
}

TEST(ConnectionStates, ConnectedThenStaleThenCommunicationLostThenReconnecting) {
    qtApp();
    QTemporaryDir dir;
    TcpPeer peer;
    peer.serve();
    vehicle::Vehicle v;
    ui::MainWindow w(v, ui::linkSourceFactory());
    w.show();
    recordInto(w, dir.path());
    ASSERT_TRUE(w.connectTo(peer.spec()));
    ASSERT_TRUE(toolbarSays(w, "connected", 3000)) << toolbarText(w);
    ASSERT_TRUE(waitUntil(
        [&] { return w.attitudePanel()->status().freshness == ui::AttitudeFreshness::Live; },
        2000));
    EXPECT_EQ(w.attitudePanel()->rollText(), QStringLiteral("+20.0°"));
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
    EXPECT_EQ(w.attitudePanel()->rollText(), QStringLiteral("+20.0°")) << "the last one, greyed";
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
    peer.close();
    ASSERT_TRUE(toolbarSays(w, "reconnecting", 3000)) << toolbarText(w);
    EXPECT_EQ(w.attitudePanel()->status().freshness, ui::AttitudeFreshness::Stale);
    w.disconnectSource();
}
