// The calibration wizard against the real firmware (imu-sitl --motion tumble --speed 4 over
// TCP): Prepare sees the device, Collect reaches 100 % only through the session, Result
// preselects by quality, Write stores the chosen S/B verified by the write-back, Verify checks the
// calibrated stream; after a restart of imu-sitl on the same storage file the device holds the
// chosen values, within 2 % of the simulator's distortions. Each page is saved to
// build/screenshots/wizard-<page>.png.
#include "../support/sim_truth.hpp"
#include "wizard_harness.hpp"

using namespace imu;
using namespace imu::wizard_test;

TEST(CalibrationWizard, TumbleThroughEveryPageStoredAcrossARestartWithin2PercentOfTruth) {
#ifndef IMU_SITL_PATH
    GTEST_SKIP() << "imu-sitl is not part of this build";
#else
    const std::string storage = tempPath("wizard_params.bin");
    const std::string truthPath = tempPath("wizard_truth.json");
    std::remove(storage.c_str());
    MagCal written{};
    {
        SitlDevice dev;
        ASSERT_TRUE(dev.start({"--motion", "tumble", "--speed", "4", "--storage",
                               QString::fromStdString(storage), "--truth-out",
                               QString::fromStdString(truthPath)}))
            << dev.error();
        ui::CalibrationWizard w(dev.vehicle(), dev.transportFn());
        w.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));

        // Prepare: the device is there and its current calibration was read.
        ASSERT_TRUE(passPrepare(w));
        QTest::qWait(500);
        shoot(&w, "prepare");
        w.next();
        ASSERT_EQ(w.currentId(), ui::CalibrationWizard::Collect);

        // Collect: Next is only possible at 100 %, and 100 % only comes from the session; every
        // RAW_IMU is taken (none lost between polls).
        ui::CollectPage* collect = w.collectPage();
        EXPECT_FALSE(collect->isComplete());
        ASSERT_TRUE(collectToComplete(w, 120000));
        EXPECT_TRUE(collect->isComplete());
        EXPECT_EQ(collect->lostSamples(), 0u);
        EXPECT_GT(collect->arrivalRateHz(), 0);
        EXPECT_TRUE(collect->blockerText().isEmpty()) << collect->blockerText().toStdString();
        shoot(&w, "collect");
        w.next();
        ASSERT_EQ(w.currentId(), ui::CalibrationWizard::Result);

        // Result: a good verdict, both methods shown, the lower heading error preselected.
        ASSERT_TRUE(w.context().report);
        EXPECT_TRUE(w.context().report->good()) << w.resultPage()->verdictText().toStdString();
        std::printf("result: %s\n%s\n", qPrintable(w.resultPage()->verdictText()),
                    qPrintable(w.resultPage()->preselectionText()));
        EXPECT_EQ(w.resultPage()->selected(), calibration::ScaleBiasSource::Diagonal);
        EXPECT_TRUE(w.resultPage()->preselectionText().contains(QStringLiteral("lowest")));
        shoot(&w, "result");
        w.next();
        ASSERT_EQ(w.currentId(), ui::CalibrationWizard::Write);
        ASSERT_EQ(w.context().chosen, calibration::ScaleBiasSource::Diagonal);

        // Write: verified, stored; the outcome says so.
        ui::WritePage* write = w.writePage();
        ASSERT_TRUE(write->startWrite());
        ASSERT_TRUE(waitUntil([&] { return !write->writeback()->busy(); }, 60000));
        const auto& outcome = write->writeback()->outcome();
        EXPECT_TRUE(outcome.success) << outcome.message;
        EXPECT_EQ(outcome.state, vehicle::DeviceCalibrationState::NewStored);
        std::printf("write: %s (%lu requests)\n", outcome.message.c_str(), outcome.requestsSent);
        const calibration::ScaleBias chosen =
            calibration::chooseScaleBias(*w.context().report, w.context().chosen);
        written = toParams(chosen.scale, chosen.offset);
        shoot(&w, "write");
        QString qerror;
        const QString json =
            QStringLiteral(IMU_TEST_SCREENSHOT_DIR) + QStringLiteral("/wizard.json");
        EXPECT_TRUE(write->exportJson(json, &qerror)) << qerror.toStdString();
        EXPECT_TRUE(write->importJson(json, &qerror)) << qerror.toStdString();
        w.next();
        ASSERT_EQ(w.currentId(), ui::CalibrationWizard::Verify);

        // Verify: the calibrated stream's field norm stays put.
        ui::VerifyPage* verify = w.verifyPage();
        ASSERT_TRUE(waitUntil([&] { return verify->finishedCheck(); }, 60000));
        EXPECT_TRUE(verify->passed()) << verify->statusText().toStdString();
        EXPECT_EQ(verify->lostSamples(), 0u);
        std::printf("verify: %s\n", qPrintable(verify->statusText()));
        shoot(&w, "verify");
        w.accept();  // Finish keeps the new calibration
        QTest::qWait(200);
    }

    // Restart on the same storage: the device holds exactly what was chosen...
    const auto stored = storedCalibration(storage);
    ASSERT_TRUE(stored);
    printParams("written", written);
    printParams("stored after restart", *stored);
    for (std::size_t i = 0; i < written.size(); ++i)
        EXPECT_FLOAT_EQ((*stored)[i], written[i]) << vehicle::kMagCalParamNames[i];

    // ... and that is within 2 % of the simulator's distortions.
    const auto truth = testing_support::readTrueScaleBias(truthPath);
    ASSERT_TRUE(truth) << truthPath;
    for (int i = 0; i < 3; ++i) {
        const double s = (*stored)[std::size_t(i)], b = (*stored)[std::size_t(i) + 3];
        const double sErr = std::abs(s - truth->scale[i]) / truth->scale[i];
        const double bErr = std::abs(b - truth->offset[i]) / truth->fieldUt;
        std::printf(
            "axis %c: S %.4f (truth %.4f) error %.2f %%; B %.3f uT (truth %.3f) error "
            "%.2f %% of F = %.1f uT\n",
            "XYZ"[i], s, truth -> scale[i], 100 * sErr, b, truth -> offset[i], 100 * bErr,
            truth -> fieldUt);
        EXPECT_LT(sErr, 0.02);
        EXPECT_LT(bErr, 0.02);
    }
    std::remove(storage.c_str());
    std::remove(truthPath.c_str());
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
