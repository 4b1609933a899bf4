// The host EKF (hostekf/host_ekf.hpp) on the firmware's RAW_IMU stream from boot equals the
// firmware's ATTITUDE_QUATERNION: one implementation, the same float arithmetic (issue #7).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "hostekf/host_ekf.hpp"
#include "port/host/sitl_board.hpp"
#include "protocol/msg_attitude.hpp"
#include "protocol/msg_sensor.hpp"
#include "protocol/parser.hpp"

using namespace imu;
namespace msg = imu::mavlink::msg;

namespace {

struct Agreement {
    std::uint64_t compared = 0;
    std::uint64_t unequal = 0;  // cycles where a quaternion component differs in any bit
    double maxDeg = 0;
    std::uint64_t gaps = 0;
    std::uint64_t relearns = 0;
};

Agreement compare(sim::ProfileKind motion, double seconds) {
    fw::host::SitlOptions o;
    o.motion = motion;
    fw::host::SitlBoard board(o);
    board.boot();
    hostekf::HostEkf host;  // firmware defaults, like the board
    mavlink::Parser parser;
    // ATTITUDE_QUATERNION goes out before RAW_IMU in a cycle: kept until that RAW_IMU arrives.
    std::unordered_map<std::uint32_t, quat::Quat<double>> firmwareByMs;
    Agreement a;
    for (int k = 1; k <= static_cast<int>(seconds * 10); ++k) {
        board.runUntil(static_cast<std::uint64_t>(k) * 100000);
        for (const std::uint8_t b : board.takeCom2Output()) {
            const mavlink::Frame* f = parser.feed(b);
            if (!f) continue;
            if (const auto q = f->as<msg::AttitudeQuaternion>()) {
                firmwareByMs[q->timeBootMs] = quat::Quat<double>(q->q1, q->q2, q->q3, q->q4);
            } else if (const auto r = f->as<msg::RawImu>()) {
                const auto e = host.step(hostekf::RawImuSample::from(*r));
                const auto it = firmwareByMs.find(static_cast<std::uint32_t>(r->timeUsec / 1000));
                if (!e || it == firmwareByMs.end()) continue;
                a.maxDeg = std::max(a.maxDeg, quat::angleBetween(e->q, it->second) * 180 / M_PI);
                // Both ran the same float arithmetic: the wire's floats are the host's, bit for
                // bit.
                bool same = true;
                for (int i = 0; i < 4; ++i)
                    same = same && static_cast<float>(e->q[i]) == static_cast<float>(it->second[i]);
                a.unequal += same ? 0 : 1;
                ++a.compared;
                firmwareByMs.erase(it);
            }
        }
    }
    a.gaps = host.counters().gaps;
    a.relearns = host.counters().referenceRelearns;
    return a;
}

}  // namespace

TEST(SitlHostEkf, EqualsTheFirmwareAttitudeOnTheDemoMotionsFromBoot) {
    for (const auto motion : {sim::ProfileKind::Static, sim::ProfileKind::RateTable,
                              sim::ProfileKind::Tumble, sim::ProfileKind::Drive}) {
        const Agreement a = compare(motion, 60.0);
        std::printf(
            "%-9s 60 s from boot: %llu compared, %llu unequal, host vs firmware max %.5f deg, "
            "%llu gaps, %llu reference relearns\n",
            sim::profileName(motion), static_cast<unsigned long long>(a.compared),
            static_cast<unsigned long long>(a.unequal), a.maxDeg,
            static_cast<unsigned long long>(a.gaps), static_cast<unsigned long long>(a.relearns));
        // The README: 5998 cycles compared per demo motion, equal to the firmware's exactly.
        EXPECT_EQ(a.compared, 5998u);
        EXPECT_EQ(a.unequal, 0u);
        EXPECT_EQ(a.gaps, 0u);
        EXPECT_LT(a.maxDeg, 1e-4);
    }
}
