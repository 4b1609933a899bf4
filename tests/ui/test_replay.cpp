// Replay and export in the GUI: a synthetic .tlog (known attitude at every instant) opens as a
// replay link, plays at 10x, seeks to the middle, and the attitude panel shows the log's
// attitude for the time it displays; a backward seek restarts the plots; a range exports to CSV
// and GPX from the GUI; a damaged log opens, counts its damage and exports what is readable.
#include <gtest/gtest.h>

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTextStream>
#include <cmath>

#include "qt_app.hpp"
#include "qt_wait.hpp"
#include "link/replay_link.hpp"
#include "log/synthetic_tlog.hpp"
#include "math/euler.hpp"
#include "math/units.hpp"
#include "ui/attitude_panel.hpp"
#include "ui/export_dialog.hpp"
#include "ui/main_window.hpp"
#include "ui/recording_controller.hpp"
#include "ui/replay_panel.hpp"
#include "ui/screenshot.hpp"
#include "vehicle/series_store.hpp"

using namespace imu;

namespace {

log::SyntheticTlogOptions syntheticLog(double seconds) {
    log::SyntheticTlogOptions o;
    o.seconds = seconds;
    o.yawRateDegS = 10;
    return o;
}

// Worst |displayed - true| of roll, pitch, yaw in degrees; the synthetic board's boot clock
// starts at 1 s, so the sample shown at time_boot t was the true attitude at t - 1.
double attitudeError(const ui::DisplayedAttitude& d, const log::SyntheticTlogOptions& o) {
    const auto e = quat::toEuler(log::syntheticAttitude(o, d.timeBootS - 1.0));
    return std::max({std::abs(wrap180(d.rollDeg - units::radToDeg(e.roll))),
                     std::abs(wrap180(d.pitchDeg - units::radToDeg(e.pitch))),
                     std::abs(wrap180(d.yawDeg - units::radToDeg(e.yaw)))});
}

int csvRows(const QString& path, double* firstTime = nullptr, double* lastTime = nullptr) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return -1;
    QTextStream in(&f);
    in.readLine();  // header
    int rows = 0;
    while (!in.atEnd()) {
        const QString line = in.readLine();
        if (line.isEmpty()) continue;
        const double t = line.section(QLatin1Char(','), 0, 0).toDouble();
        if (rows == 0 && firstTime) *firstTime = t;
        if (lastTime) *lastTime = t;
        ++rows;
    }
    return rows;
}

}  // namespace

TEST(Replay, PlaysSeeksAndEveryViewFollows) {
    qtApp();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const auto options = syntheticLog(60);
    const QString path = dir.filePath(QStringLiteral("synthetic.tlog"));
    ASSERT_TRUE(log::writeSyntheticTlog(path.toStdString(), options));

    vehicle::Vehicle v;
    ui::MainWindow w(v, ui::linkSourceFactory());
    w.show();
    QString error;
    EXPECT_FALSE(w.openLog(dir.filePath(QStringLiteral("missing.tlog")), &error));
    EXPECT_FALSE(error.isEmpty());
    ASSERT_TRUE(w.openLog(path, &error)) << error.toStdString();
    ui::ReplayPanel* panel = w.replayPanel();
    ASSERT_NE(panel->replayLink(), nullptr);
    EXPECT_TRUE(w.replayDock()->isVisible());
    EXPECT_FALSE(w.recording()->status().active) << "a replay is never recorded";
    QAction* record = w.findChild<QAction*>(QStringLiteral("recordAction"));
    ASSERT_NE(record, nullptr);
    EXPECT_FALSE(record->isEnabled()) << "the Record toggle is greyed out during a replay";
    EXPECT_NEAR(panel->replayLink()->durationS(), 60.0, 0.1);
    EXPECT_TRUE(panel->damageText().contains("no damage")) << panel->damageText().toStdString();

    panel->setSpeed(10);
    const ui::AttitudePanel* attitude = w.attitudePanel();
    ASSERT_TRUE(waitUntil([&] { return attitude->displayed().timeBootS > 3.0; }, 5000));
    // 10x: about 10 s of log per second of wall time.
    const double t0 = panel->replayLink()->logTime();
    QTest::qWait(1000);
    const double played = panel->replayLink()->logTime() - t0;
    EXPECT_GT(played, 8.0);
    EXPECT_LT(played, 12.5);
    std::printf("10x: %.2f s of log in 1 s\n", played);
    double worst = 0;
    for (int i = 0; i < 10; ++i) {
        QTest::qWait(50);
        worst = std::max(worst, attitudeError(attitude->displayed(), options));
    }
    EXPECT_LT(worst, 0.05) << "displayed attitude differs from the log's";

    // Seek to the middle, let it play a little, pause: the panel shows the log at that time.
    panel->seek(30.0);
    ASSERT_TRUE(waitUntil(
        [&] {
            const double t = attitude->displayed().timeBootS - 1.0;
            return t >= 30.0 && t < 32.0;
        },
        3000))
        << "shown: " << attitude->displayed().timeBootS;
    panel->pause();
    QTest::qWait(200);
    const ui::DisplayedAttitude shown = attitude->displayed();
    const double logTime = panel->replayLink()->logTime();
    EXPECT_NEAR(shown.timeBootS - 1.0, logTime, 0.1);
    EXPECT_LT(attitudeError(shown, options), 0.05);
    std::printf(
        "after seek to 30 s: log time %.2f s, shown yaw %.2f deg at %.2f s, error %.3f deg\n",
        logTime, shown.yawDeg, shown.timeBootS - 1.0, attitudeError(shown, options));
    EXPECT_TRUE(panel->timeText().startsWith(QLatin1String("0:3")))
        << panel->timeText().toStdString();

    // Backward: the plot series restart.
    ASSERT_GT(v.series().size(vehicle::series::kYaw), 0u);
    panel->seek(5.0);
    EXPECT_EQ(v.series().size(vehicle::series::kYaw), 0u);
    panel->play();
    ASSERT_TRUE(waitUntil([&] { return v.series().size(vehicle::series::kYaw) > 10; }, 3000));
    EXPECT_LT(attitudeError(attitude->displayed(), options), 0.05);

    // As fast as possible reaches the end; Play then starts again from the beginning.
    panel->setSpeed(0);
    ASSERT_TRUE(waitUntil([&] { return panel->replayLink()->atEnd(); }, 10000));
    panel->refresh();
    EXPECT_TRUE(panel->timeText().contains("end"));

    // Screenshot of the replay in progress, for the README.
    panel->setSpeed(1);
    panel->seek(20.0);
    panel->play();
    panel->setSelection({10.0, 40.0});
    QTest::qWait(2500);
    const QString shot = QStringLiteral(IMU_TEST_REPLAY_SCREENSHOT);
    QDir().mkpath(QFileInfo(shot).absolutePath());
    ASSERT_TRUE(ui::saveScreenshot(&w, shot, &error)) << error.toStdString();
    std::printf("screenshot: %s\n", qPrintable(shot));
    w.disconnectSource();
    EXPECT_EQ(panel->replayLink(), nullptr);
    EXPECT_TRUE(record->isEnabled());
    EXPECT_FALSE(w.replayDock()->isVisible() && panel->isEnabled() && panel->replayLink());
}

TEST(Replay, ExportsTheSelectedRangeFromTheGui) {
    qtApp();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("synthetic.tlog"));
    ASSERT_TRUE(log::writeSyntheticTlog(path.toStdString(), syntheticLog(30)));
    vehicle::Vehicle v;
    ui::MainWindow w(v, ui::linkSourceFactory());
    w.show();
    QString error;
    ASSERT_TRUE(w.openLog(path, &error)) << error.toStdString();
    EXPECT_EQ(w.openExportDialog() != nullptr, true);  // whole log by default

    w.replayPanel()->setSelection({10.0, 20.0});
    ui::ExportDialog* dialog = w.openExportDialog();
    ASSERT_NE(dialog, nullptr);
    ui::ExportRequest request = dialog->request();
    ASSERT_TRUE(request.range.fromS && request.range.toS);
    EXPECT_NEAR(*request.range.fromS, 10.0, 1e-6);
    EXPECT_NEAR(*request.range.toS, 20.0, 1e-6);
    EXPECT_TRUE(request.csvFolder.endsWith(QLatin1String("synthetic-csv")));
    request.csvFolder = dir.filePath(QStringLiteral("csv"));
    request.gpxFile = dir.filePath(QStringLiteral("track.gpx"));
    dialog->setRequest(request);
    const ui::ExportOutcome out = dialog->exportNow();
    ASSERT_TRUE(out.ok) << out.summary.toStdString();
    std::printf("%s\n", qPrintable(out.summary));
    EXPECT_TRUE(dialog->resultText().contains("CSV:"));
    EXPECT_TRUE(dialog->resultText().contains("GPX:"));

    double first = -1, last = -1;
    const int rows = csvRows(dir.filePath(QStringLiteral("csv/ATTITUDE.csv")), &first, &last);
    EXPECT_GE(rows, 995);  // 10 s at 100 Hz
    EXPECT_LE(rows, 1001);
    EXPECT_GE(first, 10.0 - 1e-6);
    EXPECT_LE(last, 20.0 + 1e-6);
    EXPECT_EQ(out.csv.rowsPerMessage.at("ATTITUDE"), std::uint64_t(rows));
    EXPECT_TRUE(QFileInfo::exists(dir.filePath(QStringLiteral("csv/GPS_RAW_INT.csv"))));
    EXPECT_NEAR(double(out.gpx.points), 50.0, 2.0);  // 10 s at 5 Hz
    QFile gpx(request.gpxFile);
    ASSERT_TRUE(gpx.open(QIODevice::ReadOnly));
    EXPECT_EQ(QString::fromUtf8(gpx.readAll()).count(QStringLiteral("<trkpt")),
              int(out.gpx.points));
    w.disconnectSource();
}

TEST(Replay, DamagedLogOpensCountsAndExportsWhatIsReadable) {
    qtApp();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("damaged.tlog"));
    ASSERT_TRUE(log::writeSyntheticTlog(path.toStdString(), syntheticLog(20)));
    {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::ReadWrite));
        const qint64 size = f.size();
        f.seek(size / 2);
        f.write(QByteArray(777, char(0x5a)));
        f.resize(size - 13);  // a cut tail as well
    }
    vehicle::Vehicle v;
    ui::MainWindow w(v, ui::linkSourceFactory());
    w.show();
    QString error;
    ASSERT_TRUE(w.openLog(path, &error)) << error.toStdString();
    ui::ReplayPanel* panel = w.replayPanel();
    EXPECT_TRUE(panel->damageText().contains("damaged bytes skipped"))
        << panel->damageText().toStdString();
    panel->setSpeed(0);
    ASSERT_TRUE(waitUntil([&] { return panel->replayLink()->atEnd(); }, 10000));
    // The panel refreshes at display rate: the last attitude shows within a frame or two.
    EXPECT_TRUE(waitUntil([&] { return w.attitudePanel()->displayed().timeBootS > 15.0; }, 2000))
        << "shown: " << w.attitudePanel()->displayed().timeBootS;

    ui::ExportRequest request;
    request.csvFolder = dir.filePath(QStringLiteral("csv"));
    const ui::ExportOutcome out = ui::exportLog(*panel->file(), request);
    ASSERT_TRUE(out.ok) << out.summary.toStdString();
    EXPECT_TRUE(out.summary.contains("skipped")) << out.summary.toStdString();
    EXPECT_GT(out.csv.rowsPerMessage.at("ATTITUDE"), 1900u);
    std::printf("%s\n", qPrintable(out.summary));
    w.disconnectSource();
}
