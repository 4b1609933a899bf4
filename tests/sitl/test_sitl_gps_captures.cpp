// Recorded-style NMEA of three u-blox receivers (LEA-5H, u-blox 8, ZED-F9P high precision; all
// fixes valid, receiver stationary) on COM1 at 9600 baud: every epoch comes out once as
// GPS_RAW_INT with a 3D fix and the GGA's position, in order. In-process on the simulated board,
// and through imu-sitl at --speed 1 and 10 (the firmware's output does not depend on the speed).
#include <gtest/gtest.h>

#include <cstdio>

#include "../support/nmea_capture.hpp"
#include "port/host/sitl_board.hpp"
#include "protocol/mavlink.hpp"
#include "protocol/msg_sensor.hpp"
#include "sitl_client.hpp"

using namespace imu;
namespace msg = imu::mavlink::msg;

namespace {

// Enough simulated time for the whole capture at 9600 baud (960 bytes/s), and 3 s more.
std::uint64_t captureDurationUs(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    return static_cast<std::uint64_t>(double(in.tellg()) / 960.0 * 1e6) + 3000000;
}

void expectEveryEpoch(const std::vector<test::CaptureEpoch>& epochs,
                      const std::vector<msg::GpsRawInt>& reports, const std::string& what) {
    SCOPED_TRACE(what);
    std::size_t wrongFix = 0, wrongPosition = 0;
    for (std::size_t i = 0; i < reports.size() && i < epochs.size(); ++i) {
        if (reports[i].fixType != 3) ++wrongFix;
        if (reports[i].lat != epochs[i].latE7 || reports[i].lon != epochs[i].lonE7) ++wrongPosition;
    }
    std::printf("%s: %zu epochs, %zu GPS_RAW_INT, %zu not 3D, %zu with another position\n",
                what.c_str(), epochs.size(), reports.size(), wrongFix, wrongPosition);
    EXPECT_GE(epochs.size(), 10u);
    EXPECT_EQ(reports.size(), epochs.size());
    EXPECT_EQ(wrongFix, 0u);
    EXPECT_EQ(wrongPosition, 0u);
}

std::vector<msg::GpsRawInt> boardReports(const std::string& path) {
    fw::host::SitlOptions o;
    o.gpsNmeaPath = path;
    fw::host::SitlBoard board(o);
    EXPECT_EQ(board.error(), "");
    board.boot();
    mavlink::Parser parser;
    std::vector<msg::GpsRawInt> reports;
    const std::uint64_t end = captureDurationUs(path);
    for (std::uint64_t t = 0; t < end; t += 100000) {
        board.runUntil(t + 100000);
        const auto bytes = board.takeCom2Output();
        parser.feed(bytes, [&](const mavlink::Frame& f) {
            if (auto m = f.as<msg::GpsRawInt>()) reports.push_back(*m);
        });
    }
    return reports;
}

std::vector<msg::GpsRawInt> sitlReports(const std::string& path, const std::string& speed) {
    const double seconds = double(captureDurationUs(path)) * 1e-6;
    test::SitlProcess sitl({"--tcp", "auto", "--no-pty", "--speed", speed, "--gps-nmea", path,
                            "--duration", std::to_string(seconds)});
    EXPECT_TRUE(sitl.started());
    auto client = test::MavClient::tcp(sitl.tcpPort());
    EXPECT_TRUE(client.ok());
    std::vector<msg::GpsRawInt> reports;
    // Until imu-sitl ends (--duration) and closes the connection.
    client.readUntil(
        std::chrono::milliseconds(static_cast<int>(seconds * 1000 / std::stod(speed)) + 10000),
        [&](const mavlink::Frame& f) {
            if (auto m = f.as<msg::GpsRawInt>()) reports.push_back(*m);
            return false;
        });
    sitl.stop();
    return reports;
}

}  // namespace

TEST(GpsCaptures, EveryEpochOnceWithItsFixOnTheSimulatedBoard) {
    for (const auto& name : test::captureNames()) {
        const std::string path = test::capturePath(name);
        expectEveryEpoch(test::captureEpochs(path), boardReports(path), name + " in-process");
    }
}

TEST(GpsCaptures, EveryEpochOnceWithItsFixThroughImuSitlAtSpeed10) {
    for (const auto& name : test::captureNames()) {
        const std::string path = test::capturePath(name);
        expectEveryEpoch(test::captureEpochs(path), sitlReports(path, "10"),
                         name + " imu-sitl --speed 10");
    }
}

TEST(GpsCaptures, EveryEpochOnceWithItsFixThroughImuSitlAtSpeed1) {
    const std::string path = test::capturePath("lea5h.nmea");
    expectEveryEpoch(test::captureEpochs(path), sitlReports(path, "1"), "lea5h imu-sitl --speed 1");
}
