// Collect without a device, fed straight into the vehicle: every RAW_IMU is taken however many
// arrive between two timer ticks; samples the ring overwrote are counted and shown; a link that
// goes quiet pauses collection with a clear "link lost" state and it resumes when samples flow.
#include "wizard_harness.hpp"

using namespace imu;
using namespace imu::wizard_test;

namespace {

void feedRaw(vehicle::Vehicle& v, int n, int start = 0) {
    for (int i = start; i < start + n; ++i) {
        vehicle::RawImuInput m;
        m.timeS = 0.01 * i;
        m.mag = {int16_t(200 + i % 50), int16_t(-100 + i % 30), int16_t(300)};
        m.accel = {0, 0, -256};
        v.ingest(m, vehicle::monotonicSeconds());
    }
}

struct NullTransport : vehicle::CalibrationTransport {
    void sendParamRead(const std::string&) override {}
    void sendParamSet(const std::string&, float) override {}
    void sendStorageWrite() override {}
};

}  // namespace

TEST(CalibrationWizardCollect, TakesEverySampleCountsLostOnesAndPausesWhenTheLinkDrops) {
    qtApp();
    vehicle::Vehicle v;
    NullTransport transport;
    ui::CalibrationWizard w(v, [&]() -> vehicle::CalibrationTransport* { return &transport; });
    w.show();
    feedRaw(v, 3);
    ASSERT_TRUE(waitUntil([&] { return w.currentPage()->isComplete(); }, 3000));
    w.next();
    ASSERT_EQ(w.currentId(), ui::CalibrationWizard::Collect);
    ui::CollectPage* collect = w.collectPage();

    // 300 samples between two ticks: all of them reach the session.
    feedRaw(v, 300);
    ASSERT_TRUE(waitUntil([&] { return w.context().session->status().received >= 300; }, 2000));
    EXPECT_EQ(w.context().session->status().received, 300u);
    EXPECT_EQ(collect->lostSamples(), 0u);

    // More than the ring holds between two ticks: the overwritten ones are counted and shown.
    const std::size_t ring = v.rawImuTap().capacity();
    feedRaw(v, int(ring) + 500, 300);
    ASSERT_TRUE(waitUntil([&] { return collect->lostSamples() > 0; }, 2000));
    std::printf("ring %zu: %llu lost; %s\n", ring,
                static_cast<unsigned long long>(collect->lostSamples()),
                qPrintable(collect->countsText()));
    EXPECT_EQ(collect->lostSamples(), 500u);
    EXPECT_EQ(w.context().session->status().received, 300u + ring);
    EXPECT_TRUE(collect->countsText().contains(QStringLiteral("500 lost")));

    // Quiet for over a second: paused, and the page says so.
    const std::size_t before = w.context().session->status().received;
    ASSERT_TRUE(waitUntil([&] { return collect->linkPaused(); }, 3000));
    EXPECT_TRUE(collect->hintText().contains(QStringLiteral("Link lost")))
        << collect->hintText().toStdString();
    EXPECT_TRUE(collect->hintText().contains(QStringLiteral("paused")));
    std::printf("paused: %s\n", qPrintable(collect->hintText()));

    // Samples again: resumed, nothing collected before was lost.
    feedRaw(v, 50, 10000);
    ASSERT_TRUE(waitUntil([&] { return !collect->linkPaused(); }, 2000));
    EXPECT_EQ(w.context().session->status().received, before + 50);
    EXPECT_FALSE(collect->hintText().contains(QStringLiteral("Link lost")));
    w.reject();
}
