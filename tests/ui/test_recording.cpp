// Recording in the GUI: a connection to the real firmware (imu-sitl) is recorded by default
// into the configured folder, the file grows while the link runs, it reads back with ATTITUDE
// frames and the GCS's own requests; an unwritable folder is reported and the link keeps going.
#include <gtest/gtest.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "qt_app.hpp"
#include "qt_wait.hpp"
#include "log/tlog_reader.hpp"
#include "ui/link_status_bar.hpp"
#include "ui/main_window.hpp"
#include "ui/recording_controller.hpp"
#include "ui/sitl_launcher.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"

using namespace imu;

namespace {

void useFolder(ui::MainWindow& w, const QString& folder) {
    ui::LogSettings s = w.recording()->settings();
    s.folder = folder;
    s.pattern = ui::LogSettings::defaultPattern();
    w.recording()->setSettings(s);
    w.recording()->setEnabled(true);
}

}  // namespace

TEST(LogSettings, NamesFilesFromThePattern) {
    const QDateTime when(QDate(2024, 5, 1), QTime(14, 3, 59));
    EXPECT_EQ(ui::logFileName(ui::LogSettings::defaultPattern(), when,
                              QStringLiteral("tcp:127.0.0.1:5760")),
              QStringLiteral("imustation-20240501-140359-tcp_127.0.0.1_5760.tlog"));
    EXPECT_EQ(ui::logFileName(QStringLiteral("{link}/{date}"), when,
                              QStringLiteral("serial:/dev/ttyUSB0:auto")),
              QStringLiteral("serial_dev_ttyUSB0_auto_20240501.tlog"));
    EXPECT_TRUE(ui::LogSettings::defaultFolder().endsWith(QLatin1String("/imustation/logs")));
}

TEST(Recording, ALinkThatNeverCameUpLeavesNoEmptyLog) {
    qtApp();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    vehicle::Vehicle v;
    ui::MainWindow w(v, ui::linkSourceFactory());
    w.show();
    useFolder(w, dir.path());
    QString error;
    // Port 1 on the loopback: nothing listens, the link keeps trying.
    ASSERT_TRUE(w.connectTo(QStringLiteral("tcp:127.0.0.1:1"), &error)) << error.toStdString();
    ASSERT_TRUE(waitUntil([&] { return w.recording()->status().active; }, 2000));
    const QString path = w.recording()->status().path;
    EXPECT_FALSE(w.recording()->status().created);
    QTest::qWait(1500);
    // Armed, but no file and no REC: the file appears with the first frame.
    EXPECT_FALSE(QFileInfo::exists(path)) << path.toStdString();
    EXPECT_FALSE(w.linkStatusBar()->recordingText().contains(QLatin1String("REC")))
        << w.linkStatusBar()->recordingText().toStdString();
    w.disconnectSource();
    EXPECT_FALSE(QFileInfo::exists(path)) << path.toStdString();
    EXPECT_TRUE(QDir(dir.path()).entryList({QStringLiteral("*.tlog")}, QDir::Files).isEmpty());
    EXPECT_TRUE(w.recording()->status().error.isEmpty());
}

TEST(Recording, RecordsTheFirmwareIntoTheConfiguredFolder) {
#ifndef IMU_SITL_PATH
    GTEST_SKIP() << "imu-sitl is not part of this build";
#else
    qtApp();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString folder = dir.filePath(QStringLiteral("logs/new"));  // created on demand
    vehicle::Vehicle v;
    ui::MainWindow w(v, ui::linkSourceFactory());
    w.show();
    useFolder(w, folder);

    ui::SitlLauncher sitl;
    QString error;
    ASSERT_TRUE(sitl.start(QStringLiteral(IMU_SITL_PATH),
                           {QStringLiteral("--motion"), QStringLiteral("tumble")}, &error))
        << error.toStdString();
    ASSERT_TRUE(sitl.waitReady(10000)) << sitl.output().toStdString();
    ASSERT_TRUE(w.connectTo(sitl.spec(), &error)) << error.toStdString();

    ui::RecordingController* rec = w.recording();
    ASSERT_TRUE(waitUntil([&] { return rec->status().bytes > 2000; }, 15000))
        << "nothing recorded; error: " << rec->status().error.toStdString();
    const ui::RecordingStatus first = rec->status();
    EXPECT_TRUE(first.active);
    EXPECT_TRUE(first.error.isEmpty());
    const QFileInfo file(first.path);
    EXPECT_EQ(QDir(file.absolutePath()).canonicalPath(), QDir(folder).canonicalPath());
    EXPECT_TRUE(
        QRegularExpression(QStringLiteral(R"(^imustation-\d{8}-\d{6}-tcp_127\.0\.0\.1_\d+\.tlog$)"))
            .match(file.fileName())
            .hasMatch())
        << file.fileName().toStdString();

    // It grows on disk (flushed every 250 ms), and the status bar says so.
    const qint64 size1 = QFileInfo(first.path).size();
    QTest::qWait(1500);
    const qint64 size2 = QFileInfo(first.path).size();
    EXPECT_GT(size2, size1 + 1000) << "the log does not grow";
    ASSERT_TRUE(
        waitUntil([&] { return w.linkStatusBar()->recordingText().contains("REC"); }, 2000));
    EXPECT_TRUE(w.linkStatusBar()->recordingText().contains(file.fileName()));
    std::printf("recorded %s: %lld bytes after ~1.5 s more, %llu frames\n",
                qPrintable(file.fileName()), static_cast<long long>(size2),
                static_cast<unsigned long long>(rec->status().frames));

    w.disconnectSource();
    EXPECT_FALSE(rec->status().active);
    EXPECT_TRUE(w.linkStatusBar()->recordingText().contains("not recording"));

    std::string why;
    const auto log = log::TlogFile::open(first.path.toStdString(), why);
    ASSERT_TRUE(log) << why;
    EXPECT_TRUE(log->report().clean()) << log->report().summary();
    std::size_t attitude = 0, requests = 0;
    for (std::size_t i = 0; i < log->size(); ++i) {
        mavlink::Frame f;
        if (!log->frame(i, f)) continue;
        if (f.msgid == 30) ++attitude;                   // ATTITUDE, received
        if (f.msgid == 21 || f.msgid == 20) ++requests;  // PARAM_REQUEST_LIST/READ, sent
    }
    EXPECT_GT(attitude, 100u);
    EXPECT_GE(requests, 1u) << "the frames the GCS sent are recorded too";
    // Microsecond timestamps, in order, spanning the recording.
    EXPECT_GT(log->durationS(), 1.5);
    std::printf("log: %zu records, %zu ATTITUDE, %zu parameter requests, %.2f s\n", log->size(),
                attitude, requests, log->durationS());
#endif
}

TEST(Recording, UnwritableFolderIsReportedAndTheLinkKeepsRunning) {
    qtApp();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    // chmod 500: unwritable for anyone but root; below a regular file: unwritable for all.
    const QString locked = dir.filePath(QStringLiteral("locked"));
    ASSERT_TRUE(QDir().mkpath(locked));
    QFile::setPermissions(locked, QFile::ReadOwner | QFile::ExeOwner);
    QFile plain(dir.filePath(QStringLiteral("plain-file")));
    ASSERT_TRUE(plain.open(QIODevice::WriteOnly));
    plain.close();
    const bool root = ::geteuid() == 0;
    const QString folder = root ? plain.fileName() + QStringLiteral("/logs") : locked;

    vehicle::Vehicle v;
    ui::MainWindow w(v, ui::linkSourceFactory());
    w.show();
    useFolder(w, folder);
    QString error;
    const int port = 20000 + int(::getpid() % 20000);
    ASSERT_TRUE(w.connectTo(QStringLiteral("udp:%1").arg(port), &error)) << error.toStdString();

    const ui::RecordingStatus s = w.recording()->status();
    EXPECT_FALSE(s.active);
    EXPECT_FALSE(s.error.isEmpty());
    EXPECT_TRUE(s.error.contains(folder)) << s.error.toStdString();
    EXPECT_EQ(w.recording()->messagesShown(), 1);
    ASSERT_TRUE(waitUntil(
        [&] { return w.linkStatusBar()->recordingText().contains("not recording:"); }, 2000));
    std::printf("reported: %s\n", qPrintable(s.error));

    // The connection is still there; toggling recording again reports nothing new.
    QTest::qWait(300);
    EXPECT_EQ(v.linkHealth().state == vehicle::LinkState::Disconnected, false);
    w.recording()->setEnabled(false);
    w.recording()->setEnabled(true);
    EXPECT_LE(w.recording()->messagesShown(), 2);
    w.disconnectSource();
    QFile::setPermissions(locked, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
}
