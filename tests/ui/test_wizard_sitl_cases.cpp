// The wizard against imu-sitl in the cases that go wrong: a link that loses 20 % of the frames
// both ways (write and verify complete or the old values come back, never a mix), cancel on
// every page (the device's parameters and its storage file stay as they were), and a motion
// about one axis only (never 100 %, and the page names the coverage problem).
#include "wizard_harness.hpp"

using namespace imu;
using namespace imu::wizard_test;

namespace {

QStringList sitlArgs(const char* motion, const std::string& storage, const char* speed = "4") {
    QStringList a{QStringLiteral("--motion"), QLatin1String(motion), QStringLiteral("--speed"),
                  QLatin1String(speed)};
    if (!storage.empty()) a << QStringLiteral("--storage") << QString::fromStdString(storage);
    return a;
}

// Drives a fresh wizard up to `page` (collecting and writing on the way as needed).
bool driveTo(ui::CalibrationWizard& w, ui::CalibrationWizard::PageId page) {
    if (!passPrepare(w)) return false;
    if (page == ui::CalibrationWizard::Prepare) return true;
    w.next();
    if (page == ui::CalibrationWizard::Collect)
        return waitUntil([&] { return w.context().session->status().received > 50; }, 10000);
    if (!collectToComplete(w, 60000)) return false;
    w.next();
    if (page == ui::CalibrationWizard::Result) return true;
    w.next();
    if (page == ui::CalibrationWizard::Write) return true;
    ui::WritePage* write = w.writePage();
    if (!write->startWrite()) return false;
    if (!waitUntil([&] { return !write->writeback()->busy(); }, 30000)) return false;
    if (!write->writeback()->outcome().success) return false;
    w.next();
    return w.currentId() == ui::CalibrationWizard::Verify;
}

const char* pageName(ui::CalibrationWizard::PageId p) {
    const char* names[] = {"Prepare", "Collect", "Result", "Write", "Verify"};
    return names[int(p)];
}

void cancelOnPages(std::initializer_list<ui::CalibrationWizard::PageId> pages) {
    const std::string storage = tempPath("wizard_cancel.bin");
    std::remove(storage.c_str());
    SitlDevice dev;
    ASSERT_TRUE(dev.start(sitlArgs("tumble", storage, "8"))) << dev.error();
    const auto before = dev.readCalibration();
    ASSERT_TRUE(before);
    const auto storedBefore = fileBytes(storage);
    printParams("device before", *before);
    for (const auto page : pages) {
        ui::CalibrationWizard w(dev.vehicle(), dev.transportFn());
        w.show();
        ASSERT_TRUE(driveTo(w, page)) << pageName(page);
        ASSERT_EQ(w.currentId(), page);
        w.reject();
        // A cancel on Verify writes the previous values back: wait until that is done.
        const auto* wb = w.writePage()->writeback();
        ASSERT_TRUE(waitUntil([&] { return !wb || !wb->busy(); }, 30000));
        if (wb)
            std::printf("cancel on %s: %s\n", pageName(page), wb->outcome().message.c_str());
        const auto after = dev.readCalibration();
        ASSERT_TRUE(after) << pageName(page);
        for (std::size_t i = 0; i < after->size(); ++i)
            EXPECT_FLOAT_EQ((*after)[i], (*before)[i])
                << "cancel on " << pageName(page) << ": " << vehicle::kMagCalParamNames[i];
        const auto storedAfter = fileBytes(storage);
        if (page == ui::CalibrationWizard::Verify) {
            // New values were stored and then the old ones again: what a restart finds is
            // checked below; the bytes may differ only if the old ones were never stored.
            EXPECT_TRUE(storedAfter.has_value());
        } else {
            EXPECT_EQ(storedAfter, storedBefore) << "storage changed by cancel on " << pageName(page);
        }
        std::printf("cancel on %s: device and storage unchanged\n", pageName(page));
    }
    dev.stop();
    const auto stored = storedCalibration(storage);
    ASSERT_TRUE(stored);
    for (std::size_t i = 0; i < stored->size(); ++i)
        EXPECT_FLOAT_EQ((*stored)[i], (*before)[i])
            << "stored after restart: " << vehicle::kMagCalParamNames[i];
    std::remove(storage.c_str());
}

}  // namespace

TEST(CalibrationWizardSitl, WriteAndVerifyThrough20PercentFrameLossCompleteOrRestoreNeverMix) {
    if (!sitlBuilt()) GTEST_SKIP() << "imu-sitl is not part of this build";
    const std::string storage = tempPath("wizard_lossy.bin");
    std::remove(storage.c_str());
    MagCal previous{}, requested{};
    vehicle::DeviceCalibrationState state{};
    {
        SitlDevice dev;
        ASSERT_TRUE(dev.start(sitlArgs("tumble", storage, "8"), "lossy:20:7:")) << dev.error();
        ui::CalibrationWizard w(dev.vehicle(), dev.transportFn());
        w.show();
        ASSERT_TRUE(driveTo(w, ui::CalibrationWizard::Write));
        ui::WritePage* write = w.writePage();
        ASSERT_TRUE(write->startWrite());
        ASSERT_TRUE(waitUntil([&] { return !write->writeback()->busy(); }, 60000));
        const auto& o = write->writeback()->outcome();
        std::printf("lossy write: %s (%lu requests)\n", o.message.c_str(), o.requestsSent);
        state = o.state;
        EXPECT_TRUE(state == vehicle::DeviceCalibrationState::NewStored ||
                    state == vehicle::DeviceCalibrationState::OldRestored)
            << vehicle::toString(state);
        for (std::size_t i = 0; i < previous.size(); ++i) {
            previous[i] = o.params[i].previous;
            requested[i] = o.params[i].requested;
        }
        if (state == vehicle::DeviceCalibrationState::NewStored) {
            w.next();
            ui::VerifyPage* verify = w.verifyPage();
            ASSERT_TRUE(waitUntil([&] { return verify->finishedCheck(); }, 30000));
            std::printf("lossy verify: %s\n", qPrintable(verify->statusText()));
            EXPECT_TRUE(verify->passed());
            w.accept();
        }
    }
    const auto stored = storedCalibration(storage);
    ASSERT_TRUE(stored);
    printParams("stored after restart", *stored);
    const MagCal& want = state == vehicle::DeviceCalibrationState::NewStored ? requested : previous;
    for (std::size_t i = 0; i < stored->size(); ++i)
        EXPECT_FLOAT_EQ((*stored)[i], want[i]) << vehicle::kMagCalParamNames[i];
    std::remove(storage.c_str());
}

TEST(CalibrationWizardSitl, CancelOnPrepareCollectAndResultLeavesTheDeviceUnchanged) {
    if (!sitlBuilt()) GTEST_SKIP() << "imu-sitl is not part of this build";
    cancelOnPages({ui::CalibrationWizard::Prepare, ui::CalibrationWizard::Collect,
                   ui::CalibrationWizard::Result});
}

TEST(CalibrationWizardSitl, CancelOnWriteBeforeConfirmingAndOnVerifyLeavesTheDeviceUnchanged) {
    if (!sitlBuilt()) GTEST_SKIP() << "imu-sitl is not part of this build";
    cancelOnPages({ui::CalibrationWizard::Write, ui::CalibrationWizard::Verify});
}

TEST(CalibrationWizardSitl, OneAxisMotionNeverCompletesAndNamesTheCoverageProblem) {
    if (!sitlBuilt()) GTEST_SKIP() << "imu-sitl is not part of this build";
    SitlDevice dev;
    ASSERT_TRUE(dev.start(sitlArgs("oneaxis", {}, "8"))) << dev.error();
    ui::CalibrationWizard w(dev.vehicle(), dev.transportFn());
    w.show();
    ASSERT_TRUE(driveTo(w, ui::CalibrationWizard::Collect));
    ui::CollectPage* collect = w.collectPage();
    EXPECT_FALSE(waitUntil([&] { return collect->progress() >= 100; }, 12000));
    const auto st = w.context().session->status();
    std::printf("oneaxis: %zu samples, coverage %.0f %%, progress %.0f\n  hint: %s\n  %s\n",
                st.received, st.coveredFraction * 100, st.progress, qPrintable(collect->hintText()),
                qPrintable(collect->blockerText()));
    EXPECT_GT(st.received, 600u);
    EXPECT_LT(collect->progress(), 100);
    EXPECT_FALSE(collect->isComplete());
    EXPECT_TRUE(collect->blockerText().contains(QStringLiteral("insufficient coverage")))
        << collect->blockerText().toStdString();
    EXPECT_TRUE(collect->hintText().contains(QStringLiteral("turn about")))
        << collect->hintText().toStdString();
    shoot(&w, "collect-oneaxis");
    w.reject();
}
