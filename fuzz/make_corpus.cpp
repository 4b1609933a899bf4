// Writes the seed corpora (fuzz/corpus/TARGET/) from the project's own writers and encoders:
//   build-fuzz/make_corpus fuzz/corpus
// mavlink: one v2 frame of every message and a v1 frame, back to back; nmea: a simulated u-blox
// epoch (firmware/port/host's generator) with and without a fix; param_storage: a flash image
// of the default parameters and the bare payload; tlog: a 2-second synthetic log; imu_csv: IMU
// and attitude CSV from the writers; cal_json: a calibration of a simulated sphere of readings;
// link_spec: the canonical text of each kind; ekf: a board at rest and one turning.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "app/params.hpp"
#include "calibration/cal_json.hpp"
#include "io/imu_csv.hpp"
#include "link/link_spec.hpp"
#include "log/synthetic_tlog.hpp"
#include "log/tlog_format.hpp"
#include "math/units.hpp"
#include "port/host/nmea_generator.hpp"
#include "port/host/ram_nvm.hpp"
#include "protocol/encoder.hpp"
#include "protocol/mavlink.hpp"
#include "storage/param_storage.hpp"

namespace fs = std::filesystem;
using namespace imu;

namespace {

fs::path gRoot;

void put(const std::string& target, const std::string& name, const void* data, std::size_t n) {
    const fs::path dir = gRoot / target;
    fs::create_directories(dir);
    std::ofstream out(dir / name, std::ios::binary);
    out.write(static_cast<const char*>(data), std::streamsize(n));
}
void put(const std::string& target, const std::string& name, const std::string& text) {
    put(target, name, text.data(), text.size());
}

void mavlinkSeeds() {
    std::string all;
    std::uint8_t seq = 0;
    std::apply(
        [&](auto... prototypes) {
            (
                [&](auto m) {
                    using M = decltype(m);
                    std::array<std::uint8_t, M::maxLength> payload{};
                    for (std::size_t i = 0; i < payload.size(); ++i)
                        payload[i] = static_cast<std::uint8_t>(0x41 + i);
                    const M msg = M::decode(payload);
                    std::array<std::uint8_t, mavlink::kMaxFrameLength> frame{};
                    const std::size_t n = mavlink::encodeFrame(msg, {seq++, 1, 1}, frame);
                    all.append(reinterpret_cast<const char*>(frame.data()), n);
                }(prototypes),
                ...);
        },
        mavlink::AllMessages{});
    put("mavlink", "every_message_v2", all);
    std::array<std::uint8_t, mavlink::kMaxFrameLength> v1{};
    mavlink::msg::Heartbeat hb;
    const std::size_t n = mavlink::encodeFrameV1(hb, {}, v1);
    put("mavlink", "heartbeat_v1", v1.data(), n);
}

void nmeaSeeds() {
    fw::host::NmeaGenerator gen;
    sim::GpsFix fix;
    fix.t = 1;
    fix.latDeg = 21.0285;
    fix.lonDeg = 105.8542;
    fix.altM = 10;
    fix.speedMps = 1.5;
    fix.courseRad = 1.2;
    fix.fixType = sim::GpsFixType::Fix3D;
    fix.satellites = 8;
    fix.hdop = 0.9;
    put("nmea", "epoch_3d_fix", gen.epoch(fix));
    sim::GpsFix none;
    none.t = 2;
    put("nmea", "epoch_no_fix", gen.epoch(none));
}

void paramSeeds() {
    fw::app::Parameters params;
    std::vector<std::uint8_t> blob(fw::app::Parameters::kBlobCapacity);
    blob.resize(params.serialize(blob.data(), blob.size()));
    put("param_storage", "default_payload", blob.data(), blob.size());
    fw::host::RamNvm nvm(4096);
    fw::storage::ParamStorage store(nvm, 1);
    store.save(blob.data(), blob.size());
    store.save(blob.data(), blob.size());  // both slots
    std::vector<std::uint8_t> image(nvm.size());
    nvm.read(0, image.data(), image.size());
    put("param_storage", "flash_image_two_copies", image.data(), image.size());
}

void tlogSeeds() {
    log::SyntheticTlogOptions o;
    o.seconds = 0.3;
    std::string bytes;
    log::generateSyntheticTlog(o, [&](std::uint64_t t, std::span<const std::uint8_t> frame) {
        std::uint8_t stamp[8];
        log::putTimestamp(t, stamp);
        bytes.append(reinterpret_cast<const char*>(stamp), 8);
        bytes.append(reinterpret_cast<const char*>(frame.data()), frame.size());
    });
    put("tlog", "synthetic_0.3s", bytes);
}

void csvSeeds() {
    std::ostringstream imuText;
    io::ImuCsvWriter writer(imuText);
    for (int i = 0; i < 5; ++i) {
        ImuSample<double> s;
        s.t = i * 0.01;
        s.gyro = quat::Vec3<double>(0.01 * i, -0.02, 0.003);
        s.accel = quat::Vec3<double>(0.1, -0.2, -9.8);
        s.mag = quat::Vec3<double>(20, 1, 45);
        s.gyroValid = s.accelValid = true;
        s.magValid = i % 2 == 0;
        writer.write(s);
    }
    put("imu_csv", "imu", imuText.str());
    put("imu_csv", "mag_only", "t,mx,my,mz\r\n0.0,20,0,45\r\n0.1,21,-1,44,\r\n");
    std::ostringstream attText;
    io::AttitudeCsvWriter att(attText, EarthFrame::Ned);
    att.write(0.0, quat::identity<double>());
    att.write(0.01, quat::Quat<double>(0.9238795, 0, 0, 0.3826834));
    put("imu_csv", "attitude", attText.str());
}

void calJsonSeeds() {
    calibration::MagCalInput in;
    for (int i = 0; i < 60; ++i) {
        const double a = i * 0.7, b = std::acos(1 - 2 * (i + 0.5) / 60.0);
        const Eigen::Vector3d u(std::sin(b) * std::cos(a), std::sin(b) * std::sin(a), std::cos(b));
        in.mag.push_back(Eigen::Vector3d(5, -3, 2) +
                         49.2 * u.cwiseProduct(Eigen::Vector3d(1.05, 0.97, 1)));
        in.accel.push_back(-units::kStandardGravity * u);
    }
    in.expected = calibration::ExpectedField{49.2, units::degToRad(66.0)};
    const auto report = calibration::calibrateMagnetometer(in);
    calibration::CalibrationFile f =
        calibration::makeCalibrationFile(report, in, calibration::ScaleBiasSource::Paper);
    f.date = "2026-12-16";
    f.location = calibration::CalibrationLocation{21.0285, 105.8542, 10};
    put("cal_json", "sphere_60", calibration::writeCalibrationJson(f));
}

void linkSpecSeeds() {
    int n = 0;
    for (const char* text :
         {"serial:/dev/ttyUSB0:921600", "/dev/ttyACM0:auto", "tcp:localhost:5760", "tcp:[::1]:5760",
          "udp:14550", "udp:192.168.1.2:14550", "replay:flight.tlog",
          "lossy:5:7:tcp:127.0.0.1:5760"}) {
        const auto r = link::parseLinkSpec(text);
        put("link_spec", "spec" + std::to_string(n++), r ? link::toString(*r.spec) : text);
    }
}

void ekfSeeds() {
    // Mode byte (bit 0: configured field), then records: flags, 9 int16 counts in 4-byte slots.
    auto record = [](std::string& out, std::uint8_t flags, const std::array<float, 9>& v) {
        out += static_cast<char>(flags);
        for (float x : v) {
            std::uint8_t slot[4] = {};
            if (flags & 8) {
                std::memcpy(slot, &x, 4);
            } else {
                const auto c = static_cast<std::int16_t>(std::lround(x));
                std::memcpy(slot, &c, 2);
            }
            out.append(reinterpret_cast<const char*>(slot), 4);
        }
    };
    std::string rest(1, '\0'), turning(1, '\1'), floats(1, '\0');
    for (int i = 0; i < 100; ++i) {
        record(rest, 7, {0, 0, 0, 0, 0, -256, 218, 0, 491});       // counts: 1 g down, 20/45 uT
        record(turning, 7, {0, 0, 144, 0, 0, -256, 218, 0, 491});  // 10 deg/s yaw
        record(floats, 15, {0, 0, 0, 0, 0, -units::standardGravity<float>, 20, 0, 45});
    }
    put("ekf", "rest_counts", rest);
    put("ekf", "yaw_counts", turning);
    put("ekf", "rest_floats", floats);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_corpus FOLDER (fuzz/corpus)\n");
        return 2;
    }
    gRoot = argv[1];
    mavlinkSeeds();
    nmeaSeeds();
    paramSeeds();
    tlogSeeds();
    csvSeeds();
    calJsonSeeds();
    linkSpecSeeds();
    ekfSeeds();
    return 0;
}
