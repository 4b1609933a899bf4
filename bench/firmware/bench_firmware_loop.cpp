// Firmware loop time per 100 Hz cycle on the host, split into drivers (I2C reads through the
// simulated bus), EKF (float) and telemetry encoding, on a tumbling simulated board.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "app/firmware_app.hpp"
#include "port/host/ram_nvm.hpp"
#include "port/host/sim_adxl345.hpp"
#include "port/host/sim_hmc5883l.hpp"
#include "port/host/sim_i2c_bus.hpp"
#include "port/host/sim_itg3205.hpp"
#include "port/host/sim_uart.hpp"
#include "protocol/mavlink.hpp"
#include "protocol/msg_param.hpp"
#include "sensors/gy85.hpp"
#include "sim/simulator.hpp"

using namespace imu;
using Clock = std::chrono::steady_clock;

namespace {

struct Column {
    const char* name;
    std::vector<double> ns;
};

void print(Column& c) {
    std::sort(c.ns.begin(), c.ns.end());
    double sum = 0;
    for (double v : c.ns) sum += v;
    const auto at = [&](double p) { return c.ns[static_cast<size_t>(p * (c.ns.size() - 1))]; };
    std::printf("%-22s %10.2f %10.2f %10.2f %10.2f\n", c.name, sum / c.ns.size() / 1000.0,
                at(0.5) / 1000.0, at(0.99) / 1000.0, c.ns.back() / 1000.0);
}

}  // namespace

int main() {
    fw::host::SimClock clock;
    fw::host::SimI2cBus bus;  // no clock: the bus time is not simulated here, only CPU time counts
    fw::host::SimItg3205 gyro;
    fw::host::SimAdxl345 accel;
    fw::host::SimHmc5883l mag;
    bus.attach(fw::drivers::itg3205::kAddress, gyro);
    bus.attach(fw::drivers::adxl345::kAddress, accel);
    bus.attach(fw::drivers::hmc5883l::kAddress, mag);
    fw::host::SimUart com1(clock, 9600), com2(clock, 921600, 1024);
    fw::host::RamNvm nvm(4096, false);
    fw::app::FirmwareApp app(fw::app::FirmwareHal{bus, com1, com2, clock, nvm});
    sim::SimConfig config;
    config.durationS = 1e6;
    sim::Simulator simulator(sim::ProfileKind::Tumble, config, 3);
    sim::SimStep first;
    simulator.next(first);
    mag.setRaw(first.counts.mag[0], -first.counts.mag[1], -first.counts.mag[2]);  // chip axes
    app.boot();
    // The true iron (diagonal part) as S/B, so the magnetometer passes the EKF's norm check.
    mavlink::Encoder gcs(255, 190);
    const auto& d = simulator.sensor().distortion();
    const char* names[6] = {"MAG_SX", "MAG_SY", "MAG_SZ", "MAG_BX", "MAG_BY", "MAG_BZ"};
    for (int i = 0; i < 6; ++i) {
        const int axis = i % 3;
        const double scale = 1.0 / d.magSoftIron(axis, axis);
        mavlink::msg::ParamSet set;
        set.paramValue = static_cast<float>(i < 3 ? scale : -scale * d.magHardIronUt[axis]);
        set.paramId = mavlink::makeText<16>(names[i]);
        std::uint8_t frame[mavlink::kMaxFrameLength];
        const std::size_t n = gcs.encode(set, frame);
        app.receive(frame, n);
    }

    constexpr int kWarmup = 500, kCycles = 20000;
    Column drivers{"drivers (3 chips)", {}}, ekf{"EKF (float)", {}},
        telemetry{"telemetry encode", {}}, total{"whole cycle", {}};
    sim::SimStep step;
    std::size_t bytes = 0;
    for (int k = 0; k < kWarmup + kCycles; ++k) {
        clock.advance(fw::app::FirmwareApp::kLoopPeriodUs);
        simulator.next(step);
        const auto& m = fw::app::kGy85Mounting;
        const auto g = fw::app::chipFromBodyCounts(m.gyro, step.counts.gyro);
        gyro.setRaw(step.counts.gyroTemperature, g[0], g[1], g[2]);
        const auto a = fw::app::chipFromBodyCounts(m.accel, step.counts.accel);
        accel.setRaw(a[0], a[1], a[2]);
        const auto h =
            fw::app::chipFromBodyCounts(m.mag, step.counts.mag, gy85::hmc5883l::kOverflow);
        mag.setRaw(h[0], h[1], h[2]);
        const uint64_t now = clock.micros();
        const auto t0 = Clock::now();
        app.readSensors();
        const auto t1 = Clock::now();
        app.estimate(now);
        const auto t2 = Clock::now();
        app.sendTelemetry(now);
        const auto t3 = Clock::now();
        bytes += com2.takeTransmitted().size();
        if (k < kWarmup) continue;
        auto ns = [](auto d) { return std::chrono::duration<double, std::nano>(d).count(); };
        drivers.ns.push_back(ns(t1 - t0));
        ekf.ns.push_back(ns(t2 - t1));
        telemetry.ns.push_back(ns(t3 - t2));
        total.ns.push_back(ns(t3 - t0));
    }
    std::printf("firmware loop on the host, %d cycles (tumble profile, 4 streams at 100 Hz)\n",
                kCycles);
    std::printf("%-22s %10s %10s %10s %10s\n", "part", "mean us", "median us", "p99 us", "max us");
    print(drivers);
    print(ekf);
    print(telemetry);
    print(total);
    const auto& c = app.filter().ekf().status().counters;
    std::printf(
        "COM2 %.0f bytes/s, %u frames dropped; EKF steps: mag rejected %lu, accel "
        "rejected %lu\n",
        bytes / ((kWarmup + kCycles) * 0.01), app.tx().counters().streamDropped,
        static_cast<unsigned long>(c.magRejected), static_cast<unsigned long>(c.accelRejected));
    return 0;
}
