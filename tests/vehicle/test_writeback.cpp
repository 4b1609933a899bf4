// Calibration write-back against a fake device over a link that loses frames both ways.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "fake_device.hpp"
#include "vehicle/calibration_writeback.hpp"

namespace imu::vehicle {
namespace {

using test::FakeDevice;
using test::LossyLink;

const Eigen::Vector3d kNewS(1.031, 0.987, 1.012);
const Eigen::Vector3d kNewB(-14.25, 6.5, 22.125);

struct Harness {
    FakeDevice device;
    LossyLink link;
    CalibrationWriteback writeback;
    double t = 0;
    FakeDevice original;

    Harness(uint64_t seed, double drop, CalibrationWritebackSettings s = {})
        : link(device, seed, drop, drop), writeback(link, s), original(device) {}

    // Runs until finished (or the limit); `each` is called once per step before delivery.
    void run(double limitS = 120, const std::function<void(double)>& each = {}) {
        for (; t < limitS && writeback.busy(); t += 0.01) {
            link.now = t;
            if (each) each(t);
            link.run(
                t, [&](const ParamValueInput& m) { writeback.onParamValue(m, t); },
                [&](const CommandAckInput& m) { writeback.onCommandAck(m, t); });
            writeback.tick(t);
        }
    }
    unsigned start() {
        link.now = t;
        return writeback.start({kNewS, kNewB}, t);
    }
    bool holds(const std::map<std::string, float>& set, bool wantNew) const {
        for (std::size_t i = 0; i < kMagCalParamCount; ++i) {
            const std::string name = kMagCalParamNames[i];
            const float want = wantNew ? static_cast<float>(i < 3 ? kNewS[static_cast<int>(i)]
                                                                  : kNewB[static_cast<int>(i) - 3])
                                       : original.ram.at(name);
            if (set.at(name) != want) return false;
        }
        return true;
    }
};

TEST(Writeback, CleanLinkWritesStoresAndVerifies) {
    Harness h(1, 0.0);
    h.start();
    h.run();
    const auto& o = h.writeback.outcome();
    std::printf("clean: %s (%lu requests, %.2f s)\n", o.message.c_str(), o.requestsSent, h.t);
    ASSERT_TRUE(o.finished);
    EXPECT_TRUE(o.success);
    EXPECT_EQ(o.state, DeviceCalibrationState::NewStored);
    EXPECT_TRUE(h.holds(h.device.ram, true));
    EXPECT_TRUE(h.holds(h.device.stored, true));
    EXPECT_EQ(h.device.ram.at("MAG_DEC"), -1.74f);  // nothing else touched
    for (const auto& p : o.params) {
        EXPECT_TRUE(p.previousKnown);
        EXPECT_EQ(p.holds, ParamHolds::New) << p.name;
    }
    EXPECT_EQ(o.params[1].previous, 1.02f);
}

TEST(Writeback, TwentyPercentLossBothWaysCompletesOrRestoresNeverAMix) {
    int completed = 0, restored = 0, mixed = 0, unchanged = 0;
    double worstS = 0, sumS = 0;
    unsigned long requests = 0;
    constexpr int kSeeds = 300;
    for (int seed = 1; seed <= kSeeds; ++seed) {
        Harness h(static_cast<uint64_t>(seed), 0.2);
        h.start();
        h.run();
        const auto& o = h.writeback.outcome();
        ASSERT_TRUE(o.finished) << "seed " << seed << " still " << toString(o.phase);
        worstS = std::max(worstS, h.t);
        sumS += h.t;
        requests += o.requestsSent;
        switch (o.state) {
            case DeviceCalibrationState::NewStored:
                ++completed;
                EXPECT_TRUE(h.holds(h.device.ram, true)) << seed;
                EXPECT_TRUE(h.holds(h.device.stored, true)) << seed;
                break;
            case DeviceCalibrationState::OldRestored:
                ++restored;
                EXPECT_TRUE(h.holds(h.device.ram, false)) << seed;
                EXPECT_TRUE(h.holds(h.device.stored, false)) << seed;
                break;
            case DeviceCalibrationState::Unchanged:
                ++unchanged;
                EXPECT_TRUE(h.holds(h.device.ram, false)) << seed;
                break;
            default:
                ++mixed;
                ADD_FAILURE() << "seed " << seed << ": " << o.message;
        }
    }
    std::printf(
        "20%% loss both ways, %d seeds: %d completed, %d restored, %d unchanged, %d "
        "mixed; %.2f s mean, %.2f s worst, %.1f requests mean\n",
        kSeeds, completed, restored, unchanged, mixed, sumS / kSeeds, worstS,
        double(requests) / kSeeds);
    EXPECT_EQ(mixed, 0);
    // The README: 300 completed (2.8 s mean, 6.4 s worst; simulated time, so exact per seed).
    EXPECT_EQ(completed, kSeeds);
    EXPECT_NEAR(sumS / kSeeds, 2.8, 0.05);
    EXPECT_NEAR(worstS, 6.4, 0.05);
}

TEST(Writeback, StaleEchoDoesNotCompleteANewAttempt) {
    Harness h(3, 0.0);
    // Attempt 1 writes other values, then is abandoned while its echoes are still to come.
    h.link.now = h.t;
    const unsigned first =
        h.writeback.start({Eigen::Vector3d(1.5, 1.5, 1.5), Eigen::Vector3d(50, 50, 50)}, h.t);
    h.run(0.1);  // abandoned half way
    const unsigned second = h.start();
    EXPECT_NE(first, second);
    // The device now loses every PARAM_SET, so only stale echoes could answer attempt 2.
    h.link.linkUp = true;
    bool injected = false;
    h.run(30, [&](double t) {
        if (h.writeback.outcome().phase == WritebackPhase::Writing && !injected) {
            injected = true;
            for (std::size_t i = 0; i < kMagCalParamCount; ++i) {
                // Echo of attempt 1's value, and one of the right value "received" earlier.
                h.link.inject({kMagCalParamNames[i], i < 3 ? 1.5f : 50.0f, 9, 0, 0});
                h.writeback.onParamValue(
                    {kMagCalParamNames[i],
                     static_cast<float>(i < 3 ? kNewS[int(i)] : kNewB[int(i) - 3]), 9, 0, 0},
                    t - 1.0);
            }
            h.link.linkUp = false;  // the real echoes never arrive
        }
    });
    const auto& o = h.writeback.outcome();
    std::printf("stale echoes: %s\n", o.message.c_str());
    EXPECT_TRUE(injected);
    EXPECT_EQ(o.attempt, second);
    EXPECT_FALSE(o.success);
    EXPECT_NE(o.state, DeviceCalibrationState::NewStored);
    EXPECT_FALSE(o.newValuesStored);
}

TEST(Writeback, CancelAtEveryStepLeavesTheDeviceUnchanged) {
    const WritebackPhase phases[] = {WritebackPhase::ReadingPrevious, WritebackPhase::Writing,
                                     WritebackPhase::Storing, WritebackPhase::Verifying};
    for (WritebackPhase at : phases) {
        for (int seed = 1; seed <= 40; ++seed) {
            Harness h(static_cast<uint64_t>(seed), 0.2);
            h.start();
            bool cancelled = false;
            h.run(120, [&](double t) {
                if (!cancelled && h.writeback.outcome().phase == at) {
                    cancelled = true;
                    h.writeback.cancel(t);
                }
            });
            const auto& o = h.writeback.outcome();
            if (!cancelled) continue;  // finished before reaching that phase (a lost answer)
            ASSERT_TRUE(o.finished);
            EXPECT_TRUE(o.cancelled);
            EXPECT_TRUE(o.state == DeviceCalibrationState::Unchanged ||
                        o.state == DeviceCalibrationState::OldRestored)
                << toString(at) << " seed " << seed << ": " << o.message;
            EXPECT_TRUE(h.holds(h.device.ram, false)) << toString(at) << " seed " << seed;
            EXPECT_TRUE(h.holds(h.device.stored, false)) << toString(at) << " seed " << seed;
            if (seed == 1) std::printf("cancel while %s: %s\n", toString(at), o.message.c_str());
        }
    }
}

TEST(Writeback, RefusedStorageRestoresThePreviousValues) {
    Harness h(5, 0.0);
    h.device.storageResult = mavlink::MAV_RESULT_FAILED;
    h.start();
    h.run();
    const auto& o = h.writeback.outcome();
    std::printf("storage refused: %s\n", o.message.c_str());
    EXPECT_FALSE(o.success);
    // Refused: the stored set never changed, so the RAM restore is all that is needed.
    EXPECT_TRUE(h.holds(h.device.ram, false));
    EXPECT_TRUE(h.holds(h.device.stored, false));
    EXPECT_EQ(o.state, DeviceCalibrationState::OldRestored);
    EXPECT_NE(o.message.find("refused"), std::string::npos);
}

TEST(Writeback, DeviceRejectingAValueIsRestoredAndNamed) {
    Harness h(6, 0.0);
    h.device.range["MAG_SY"] = {0.99f, 1.01f};  // a firmware with a tighter range
    h.start();
    h.run();
    const auto& o = h.writeback.outcome();
    std::printf("rejected value: %s\n", o.message.c_str());
    EXPECT_EQ(o.state, DeviceCalibrationState::OldRestored);
    EXPECT_NE(o.message.find("MAG_SY"), std::string::npos);
    EXPECT_TRUE(h.holds(h.device.ram, false));
    EXPECT_TRUE(h.holds(h.device.stored, false));
}

TEST(Writeback, LinkDyingMidWriteReportsExactlyWhatIsKnown) {
    Harness h(7, 0.0);
    h.start();
    h.run(120, [&](double) {
        if (h.writeback.outcome().phase == WritebackPhase::Writing && h.device.sets >= 3)
            h.link.linkUp = false;
    });
    const auto& o = h.writeback.outcome();
    std::printf("link died: %s (%.1f s)\n", o.message.c_str(), h.t);
    ASSERT_TRUE(o.finished);
    EXPECT_EQ(o.state, DeviceCalibrationState::Mixed);
    EXPECT_NE(o.message.find("unknown"), std::string::npos);
}

TEST(Writeback, OutOfRangeValuesAreRefusedBeforeSending) {
    Harness h(8, 0.0);
    h.link.now = 0;
    h.writeback.start({Eigen::Vector3d(1, 2.5, 1), Eigen::Vector3d::Zero()}, 0);
    const auto& o = h.writeback.outcome();
    EXPECT_TRUE(o.finished);
    EXPECT_EQ(o.state, DeviceCalibrationState::Unchanged);
    EXPECT_NE(o.message.find("MAG_SY"), std::string::npos);
    EXPECT_EQ(o.requestsSent, 0u);
}

}  // namespace
}  // namespace imu::vehicle
