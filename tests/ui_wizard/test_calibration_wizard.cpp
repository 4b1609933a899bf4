// The calibration wizard against the real firmware (imu-sitl --motion tumble --speed 4 over
// TCP): Prepare sees the device, Collect reaches 100 % only through the session, Result is good,
// Write stores the chosen S/B verified by the write-back, Verify checks the calibrated stream.
// Each page is saved to build/screenshots/wizard-<page>.png.
#include <gtest/gtest.h>

#include <QDir>
#include <QTest>
#include <cstdio>

#include "qt_app.hpp"
#include "ui/calibration_wizard.hpp"
#include "ui/calibration_wizard_pages.hpp"
#include "ui/calibration_wizard_transport.hpp"
#include "ui/screenshot.hpp"
#include "ui/sitl_launcher.hpp"
#include "vehicle/clock.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"

using namespace imu;

namespace {

template <typename Pred>
bool waitUntil(Pred pred, int timeoutMs) {
    for (int waited = 0; waited < timeoutMs; waited += 20) {
        if (pred()) return true;
        QTest::qWait(20);
    }
    return pred();
}

void shoot(QWidget* w, const char* page) {
    QTest::qWait(300);  // let the plots replot and the window settle
    const QString dir = QStringLiteral(IMU_TEST_SCREENSHOT_DIR);
    QDir().mkpath(dir);
    const QString path = dir + QStringLiteral("/wizard-%1.png").arg(QLatin1String(page));
    QString error;
    EXPECT_TRUE(ui::saveScreenshot(w, path, &error)) << error.toStdString();
    std::printf("screenshot %s\n", qPrintable(path));
}

}  // namespace

TEST(CalibrationWizard, TumbleThroughEveryPageAgainstTheFirmware) {
#ifndef IMU_SITL_PATH
    GTEST_SKIP() << "imu-sitl is not part of this build";
#else
    qtApp();
    ui::SitlLauncher sitl;
    QString qerror;
    ASSERT_TRUE(sitl.start(QStringLiteral(IMU_SITL_PATH),
                           {QStringLiteral("--motion"), QStringLiteral("tumble"),
                            QStringLiteral("--speed"), QStringLiteral("4")},
                           &qerror))
        << qerror.toStdString();
    ASSERT_TRUE(sitl.waitReady(10000)) << sitl.output().toStdString();

    vehicle::Vehicle v;
    std::string error;
    auto source = vehicle::MavlinkTelemetrySource::fromSpec(sitl.spec().toStdString(), v, error);
    ASSERT_TRUE(source) << error;
    ASSERT_TRUE(source->start(error)) << error;
    ui::MavlinkCalibrationTransport transport(*source);

    ui::CalibrationWizard w(v, [&]() -> vehicle::CalibrationTransport* { return &transport; });
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));

    // Prepare: the device is there and its current calibration was read.
    auto* prepare = dynamic_cast<ui::PreparePage*>(w.currentPage());
    ASSERT_NE(prepare, nullptr);
    ASSERT_TRUE(waitUntil([&] { return prepare->connected(); }, 15000));
    ASSERT_TRUE(waitUntil(
        [&] {
            for (const auto& p : w.context().deviceCalibration)
                if (!p) return false;
            return true;
        },
        15000));
    QTest::qWait(500);
    shoot(&w, "prepare");
    w.next();
    ASSERT_EQ(w.currentId(), ui::CalibrationWizard::Collect);

    // Collect: Next is only possible at 100 %, and 100 % only comes from the session.
    ui::CollectPage* collect = w.collectPage();
    EXPECT_FALSE(collect->isComplete());
    ASSERT_TRUE(waitUntil([&] { return collect->progress() >= 100; }, 180000))
        << "progress " << collect->progress() << ", hint " << w.context().session->status().hint;
    const auto st = w.context().session->status();
    std::printf("collect: %zu samples, %.1f Hz, coverage %.0f %%, progress %.0f\n", st.received,
                st.rateHz, st.coveredFraction * 100, st.progress);
    EXPECT_TRUE(collect->isComplete());
    shoot(&w, "collect");
    w.next();
    ASSERT_EQ(w.currentId(), ui::CalibrationWizard::Result);

    // Result: a good verdict, both methods shown.
    ASSERT_TRUE(w.context().report);
    EXPECT_TRUE(w.context().report->good()) << w.resultPage()->verdictText().toStdString();
    std::printf("result: %s\n", qPrintable(w.resultPage()->verdictText()));
    shoot(&w, "result");
    w.next();
    ASSERT_EQ(w.currentId(), ui::CalibrationWizard::Write);

    // Write: verified, stored; the outcome says so.
    ui::WritePage* write = w.writePage();
    ASSERT_TRUE(write->startWrite());
    ASSERT_TRUE(waitUntil([&] { return !write->writeback()->busy(); }, 60000));
    const auto& outcome = write->writeback()->outcome();
    EXPECT_TRUE(outcome.success) << outcome.message;
    EXPECT_EQ(outcome.state, vehicle::DeviceCalibrationState::NewStored);
    std::printf("write: %s (%lu requests)\n", outcome.message.c_str(), outcome.requestsSent);
    shoot(&w, "write");
    const QString json = QStringLiteral(IMU_TEST_SCREENSHOT_DIR) + QStringLiteral("/wizard.json");
    EXPECT_TRUE(write->exportJson(json, &qerror)) << qerror.toStdString();
    EXPECT_TRUE(write->importJson(json, &qerror)) << qerror.toStdString();
    w.next();
    ASSERT_EQ(w.currentId(), ui::CalibrationWizard::Verify);

    // Verify: the calibrated stream's field norm stays put.
    ui::VerifyPage* verify = w.verifyPage();
    ASSERT_TRUE(waitUntil([&] { return verify->finishedCheck(); }, 60000));
    EXPECT_TRUE(verify->passed());
    shoot(&w, "verify");

    w.close();
    source->stop();
#endif
}

namespace {
struct CountingTransport : vehicle::CalibrationTransport {
    int reads = 0, sets = 0, stores = 0;
    void sendParamRead(const std::string&) override { ++reads; }
    void sendParamSet(const std::string&, float) override { ++sets; }
    void sendStorageWrite() override { ++stores; }
};
}  // namespace

TEST(CalibrationWizard, CancelWhileCollectingSendsNothing) {
    qtApp();
    vehicle::Vehicle v;
    CountingTransport transport;
    ui::CalibrationWizard w(v, [&]() -> vehicle::CalibrationTransport* { return &transport; });
    auto feed = [&](int n) {
        for (int i = 0; i < n; ++i) {
            vehicle::RawImuInput m;
            m.timeS = vehicle::monotonicSeconds();
            m.mag = {int16_t(200 + i % 50), int16_t(-100 + i % 30), int16_t(300)};
            m.accel = {0, 0, -256};
            v.ingest(m, vehicle::monotonicSeconds());
            QTest::qWait(10);
        }
    };
    w.show();
    feed(5);
    ASSERT_TRUE(waitUntil([&] { return w.currentPage()->isComplete(); }, 3000));
    w.next();
    ASSERT_EQ(w.currentId(), ui::CalibrationWizard::Collect);
    feed(100);
    EXPECT_GT(w.context().session->status().received, 10u);
    EXPECT_LT(w.collectPage()->progress(), 100);
    EXPECT_FALSE(w.collectPage()->isComplete());
    w.reject();
    feed(5);
    EXPECT_EQ(transport.reads + transport.sets + transport.stores, 0);
}
