// MAVLink codec speed: parser throughput (MB/s) on the firmware's telemetry mix, with and without
// line noise, and encoding time per message.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "protocol/mavlink.hpp"

using namespace imu::mavlink;

namespace {

template <typename M>
void appendFrame(std::vector<std::uint8_t>& stream, Encoder& encoder, const M& msg) {
    std::array<std::uint8_t, kMaxFrameLength> buffer{};
    const std::size_t n = encoder.encode(msg, buffer);
    stream.insert(stream.end(), buffer.begin(), buffer.begin() + static_cast<long>(n));
}

// One second of the default telemetry: ATTITUDE, ATTITUDE_QUATERNION, RAW_IMU, SCALED_IMU at
// 100 Hz, GPS_RAW_INT at 5 Hz, HEARTBEAT and SYS_STATUS at 1 Hz.
std::vector<std::uint8_t> telemetrySecond(double noiseFraction) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1, 1);
    Encoder encoder(1, MAV_COMP_ID_IMU);
    std::vector<std::uint8_t> stream;
    auto noise = [&](std::size_t frameBytes) {
        const auto n = static_cast<std::size_t>(static_cast<double>(frameBytes) * noiseFraction);
        for (std::size_t i = 0; i < n; ++i) stream.push_back(static_cast<std::uint8_t>(rng()));
    };
    for (std::uint32_t tick = 0; tick < 100; ++tick) {
        const std::size_t before = stream.size();
        const std::uint32_t t = 10 * tick;
        appendFrame(stream, encoder,
                    msg::Attitude{t, u(rng), u(rng), 3 * u(rng), u(rng), u(rng), u(rng)});
        appendFrame(stream, encoder,
                    msg::AttitudeQuaternion{.timeBootMs = t,
                                            .q1 = u(rng),
                                            .q2 = u(rng),
                                            .q3 = u(rng),
                                            .q4 = u(rng),
                                            .rollspeed = u(rng)});
        appendFrame(stream, encoder,
                    msg::RawImu{.timeUsec = 1000ull * t,
                                .xacc = 12,
                                .yacc = -3,
                                .zacc = -256,
                                .xgyro = 5,
                                .ygyro = -2,
                                .zgyro = 1,
                                .xmag = 120,
                                .ymag = -40,
                                .zmag = 300});
        appendFrame(stream, encoder,
                    msg::ScaledImu{.timeBootMs = t,
                                   .xacc = 20,
                                   .yacc = -5,
                                   .zacc = -1000,
                                   .xgyro = 3,
                                   .xmag = 200,
                                   .ymag = 10,
                                   .zmag = 420});
        if (tick % 20 == 0) {
            appendFrame(stream, encoder,
                        msg::GpsRawInt{.timeUsec = 1000ull * t,
                                       .lat = 523456789,
                                       .lon = 134567890,
                                       .alt = 35000,
                                       .eph = 120,
                                       .epv = 180,
                                       .vel = 12,
                                       .cog = 9000,
                                       .fixType = GPS_FIX_TYPE_3D_FIX,
                                       .satellitesVisible = 9});
        }
        if (tick == 0) {
            appendFrame(stream, encoder,
                        msg::Heartbeat{.type = MAV_TYPE_ONBOARD_CONTROLLER,
                                       .autopilot = MAV_AUTOPILOT_INVALID,
                                       .systemStatus = MAV_STATE_ACTIVE});
            appendFrame(stream, encoder,
                        msg::SysStatus{.onboardControlSensorsPresent = 0x200027,
                                       .onboardControlSensorsEnabled = 0x200027,
                                       .onboardControlSensorsHealth = 0x200027,
                                       .load = 230});
        }
        noise(stream.size() - before);
    }
    return stream;
}

void parseStream(benchmark::State& state, const std::vector<std::uint8_t>& stream) {
    std::uint64_t frames = 0;
    for (auto _ : state) {
        Parser parser;
        for (std::uint8_t b : stream) {
            if (const Frame* f = parser.feed(b)) frames += f->verified();
        }
        benchmark::DoNotOptimize(frames);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
    state.counters["frames/s"] =
        benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}

void BM_ParseTelemetry(benchmark::State& state) {
    static const auto stream = telemetrySecond(0.0);
    parseStream(state, stream);
}
BENCHMARK(BM_ParseTelemetry);

void BM_ParseTelemetryWithTenPercentNoise(benchmark::State& state) {
    static const auto stream = telemetrySecond(0.1);
    parseStream(state, stream);
}
BENCHMARK(BM_ParseTelemetryWithTenPercentNoise);

template <typename M>
void encodeMessage(benchmark::State& state, const M& msg) {
    Encoder encoder(1, 1);
    std::array<std::uint8_t, kMaxFrameLength> buffer{};
    for (auto _ : state) {
        benchmark::DoNotOptimize(msg);
        benchmark::DoNotOptimize(encoder.encode(msg, buffer));
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_EncodeAttitude(benchmark::State& state) {
    encodeMessage(state, msg::Attitude{1000, 0.1f, -0.2f, 1.5f, 0.01f, 0.02f, 0.03f});
}
BENCHMARK(BM_EncodeAttitude);

void BM_EncodeRawImu(benchmark::State& state) {
    encodeMessage(state, msg::RawImu{.timeUsec = 123456,
                                     .xacc = 1,
                                     .yacc = 2,
                                     .zacc = 3,
                                     .xgyro = 4,
                                     .ygyro = 5,
                                     .zgyro = 6,
                                     .xmag = 7,
                                     .ymag = 8,
                                     .zmag = 9});
}
BENCHMARK(BM_EncodeRawImu);

void BM_EncodeStatustext(benchmark::State& state) {
    encodeMessage(state, msg::Statustext{.severity = MAV_SEVERITY_INFO,
                                         .text = makeText<50>("EKF initialised from mag")});
}
BENCHMARK(BM_EncodeStatustext);

void BM_DecodeAttitude(benchmark::State& state) {
    std::array<std::uint8_t, msg::Attitude::maxLength> payload{};
    msg::Attitude{1000, 0.1f, -0.2f, 1.5f, 0.01f, 0.02f, 0.03f}.encode(payload);
    for (auto _ : state) {
        benchmark::DoNotOptimize(payload);
        benchmark::DoNotOptimize(msg::Attitude::decode(payload));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecodeAttitude);

}  // namespace
