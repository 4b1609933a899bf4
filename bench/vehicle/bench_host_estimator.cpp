// The live host EKF (hostekf/host_estimator.hpp) as the GUI runs it: a synthetic 100 Hz stream
// fed into a Vehicle one display frame (1/30 s) at a time, HostEstimator::update() after each.
// Prints RAW_IMU steps per second of update() time, the cost of one display tick, and the
// catch-up when turned on with a full tap (4096 samples).
#include <chrono>
#include <cstdio>
#include <vector>

#include "hostekf/host_estimator.hpp"
#include "log/synthetic_tlog.hpp"
#include "protocol/parser.hpp"
#include "vehicle/mavlink_adapter.hpp"

using namespace imu;
using Clock = std::chrono::steady_clock;

namespace {

struct Record {
    double t;
    std::vector<std::uint8_t> frame;
};

double seconds(Clock::duration d) {
    return std::chrono::duration<double>(d).count();
}

}  // namespace

int main() {
    log::SyntheticTlogOptions o;
    o.seconds = 300;
    std::vector<Record> records;
    log::generateSyntheticTlog(o, [&](std::uint64_t us, std::span<const std::uint8_t> f) {
        records.push_back({double(us - o.startUs) * 1e-6, {f.begin(), f.end()}});
    });

    vehicle::Vehicle v;
    vehicle::MavlinkAdapter adapter(v);
    mavlink::Parser parser;
    hostekf::HostEstimator host(v);
    host.setEnabled(true);
    Clock::duration inUpdate{};
    double worstTickMs = 0;
    unsigned long ticks = 0;
    const auto tick = [&] {
        const auto t0 = Clock::now();
        host.update();
        const auto d = Clock::now() - t0;
        inUpdate += d;
        worstTickMs = std::max(worstTickMs, seconds(d) * 1e3);
        ++ticks;
    };
    double nextTick = 1.0 / 30;
    for (const Record& r : records) {
        while (r.t >= nextTick) {
            tick();
            nextTick += 1.0 / 30;
        }
        parser.feed(r.frame, [&](const mavlink::Frame& f) { adapter.ingest(f, r.t); });
    }
    tick();
    const auto& s = host.status();
    std::printf("host estimator, live (synthetic %.0f s at 100 Hz, update() every 1/30 s):\n",
                o.seconds);
    std::printf("  %llu RAW_IMU stepped, %llu matched with the firmware, %llu lost\n",
                (unsigned long long)s.samples, (unsigned long long)s.compared,
                (unsigned long long)s.lost);
    std::printf("  %.0f steps/s of update() time; display tick mean %.4f ms, worst %.3f ms\n",
                double(s.samples) / seconds(inUpdate), seconds(inUpdate) * 1e3 / double(ticks),
                worstTickMs);
    std::printf("  share of one core at 100 Hz: %.3f %%\n", seconds(inUpdate) / o.seconds * 100.0);

    // Turning it on with a full tap: the first update steps all 4096 held samples.
    hostekf::HostEstimator late(v);
    const auto t0 = Clock::now();
    late.setEnabled(true);
    late.update();
    const double catchUp = seconds(Clock::now() - t0);
    std::printf("  turned on with a full tap: %llu samples in %.2f ms (%.0f steps/s)\n",
                (unsigned long long)late.status().samples, catchUp * 1e3,
                double(late.status().samples) / catchUp);
    return 0;
}
