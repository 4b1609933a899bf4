// Against the real firmware (imu-sitl): record a few seconds, compare the log with what arrived
// on the link (counts and values), export it, run the host EKF over the raw stream and compare
// with the firmware's attitude; the record/export/replay CLI end to end.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <thread>

#include "../support/sitl_child.hpp"
#include "hostekf/host_ekf_replay.hpp"
#include "link/link_factory.hpp"
#include "link/link_runner.hpp"
#include "link/link_spec.hpp"
#include "log/tlog_export.hpp"
#include "log/tlog_reader.hpp"
#include "log/tlog_recorder.hpp"
#include "log_test_util.hpp"
#include "math/units.hpp"
#include "protocol/encoder.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/msg_sensor.hpp"
#include "protocol/parser.hpp"
#include "protocol/text.hpp"
#include "sim/truth_json.hpp"

namespace {

using namespace imu::log;
using namespace imu::hostekf;
namespace mav = imu::mavlink;

std::vector<std::string> onTcp(std::vector<std::string> args) {
    args.insert(args.begin(), {"--tcp", "auto", "--no-pty"});
    return args;
}

// imu-sitl as a child process, ready once it printed its TCP port.
class Sitl : public imu::test::SitlChild {
  public:
    explicit Sitl(std::vector<std::string> args)
        : SitlChild(IMU_SITL_PATH, onTcp(std::move(args))) {}
    int port() const { return tcpPort(); }
};

struct Recording {
    std::map<std::uint32_t, std::uint64_t> framesById;  // as parsed off the link
    std::vector<mav::msg::RawImu> raw;
};

struct ParamToSet {
    const char* id;
    float value;
};

// Records from the SITL for `seconds` (or until it stops sending for 1 s) into `path`; after
// `setAfterS` sends `sets` as PARAM_SET (recorded like everything sent).
Recording record(int port, const std::string& path, double seconds,
                 const std::vector<ParamToSet>& sets = {}, double setAfterS = 0.5) {
    Recording seen;
    TlogWriter writer;
    EXPECT_TRUE(writer.open(path)) << writer.lastError();
    TlogRecorder recorder(writer);
    mav::Parser parser;
    std::mutex mutex;
    auto lastBytes = std::chrono::steady_clock::now();
    imu::link::LinkRunner runner(imu::link::makeLink(
        *imu::link::parseLinkSpec("tcp:127.0.0.1:" + std::to_string(port)).spec));
    runner.setBytesCallback([&](std::span<const std::uint8_t> bytes) {
        recorder.received(bytes);
        std::lock_guard lock(mutex);
        lastBytes = std::chrono::steady_clock::now();
        parser.feed(bytes, [&](const mav::Frame& f) {
            ++seen.framesById[f.msgid];
            if (auto r = f.as<mav::msg::RawImu>()) seen.raw.push_back(*r);
        });
    });
    runner.start();
    EXPECT_TRUE(runner.waitForState(imu::link::LinkState::Open, std::chrono::seconds(5)));
    mav::Encoder gcs(255, 190);
    std::uint8_t frame[mav::kMaxFrameLength];
    const std::size_t n = gcs.encode(mav::msg::ParamRequestList{}, frame);
    EXPECT_TRUE(runner.send({frame, n}));
    recorder.sent({frame, n});
    const auto start = std::chrono::steady_clock::now();
    bool setsSent = sets.empty();
    while (std::chrono::steady_clock::now() - start < std::chrono::duration<double>(seconds)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (!setsSent &&
            std::chrono::steady_clock::now() - start > std::chrono::duration<double>(setAfterS)) {
            for (const ParamToSet& p : sets) {
                mav::msg::ParamSet set;
                set.targetSystem = 1;
                set.targetComponent = 1;
                set.paramId = mav::makeText<16>(p.id);
                set.paramValue = p.value;
                set.paramType = 9;  // REAL32
                const std::size_t m = gcs.encode(set, frame);
                EXPECT_TRUE(runner.send({frame, m}));
                recorder.sent({frame, m});
            }
            setsSent = true;
        }
        std::lock_guard lock(mutex);
        if (std::chrono::steady_clock::now() - lastBytes > std::chrono::seconds(1)) break;
    }
    runner.stop();
    writer.close();
    EXPECT_EQ(writer.stats().recordsDropped, 0u);
    return seen;
}

TEST(LogSitl, RecordedLogHoldsWhatArrivedAndExports) {
    Sitl sitl({"--motion", "tumble"});
    ASSERT_GT(sitl.port(), 0);
    imu::test::TempDir dir;
    const auto seen = record(sitl.port(), dir.file("sitl.tlog"), 3.0);
    std::string error;
    const auto file = TlogFile::open(dir.file("sitl.tlog"), error);
    ASSERT_TRUE(file) << error;
    EXPECT_TRUE(file->report().clean()) << file->report().summary();
    std::map<std::uint32_t, std::uint64_t> inLog;
    std::vector<mav::msg::RawImu> raw;
    mav::Frame f;
    for (std::size_t i = 0; i < file->size(); ++i) {
        file->frame(i, f);
        if (f.sysid == 255) continue;  // what we sent
        ++inLog[f.msgid];
        if (auto r = f.as<mav::msg::RawImu>()) raw.push_back(*r);
    }
    EXPECT_EQ(inLog, seen.framesById);
    ASSERT_EQ(raw.size(), seen.raw.size());
    EXPECT_GT(raw.size(), 250u);  // 100 Hz for about 3 s
    for (std::size_t i = 0; i < raw.size(); ++i) {
        ASSERT_EQ(raw[i].timeUsec, seen.raw[i].timeUsec);
        ASSERT_EQ(raw[i].xacc, seen.raw[i].xacc);
        ASSERT_EQ(raw[i].zmag, seen.raw[i].zmag);
    }
    EXPECT_GT(inLog[mav::msg::ParamValue::id], 10u);
    const auto csv = exportCsv(*file, dir.file("csv"));
    ASSERT_TRUE(csv.ok()) << csv.error;
    EXPECT_EQ(csv.rowsPerMessage.at("RAW_IMU"), raw.size());
    EXPECT_EQ(csv.rowsPerMessage.at("PARAM_REQUEST_LIST"), 1u);
    std::printf("recorded %zu records from imu-sitl (%zu RAW_IMU), exported %zu CSV files\n",
                file->size(), raw.size(), csv.files.size());
}

// The simulated earth field (NED, uT) from imu-sitl --truth-out.
imu::quat::Vec3<double> simulatedField(const imu::test::TempDir& dir) {
    const std::string truth = dir.file("truth.json");
    const std::string cmd = std::string(IMU_SITL_PATH) +
                            " --tcp 0 --no-pty --duration 0.01 --truth-out " + truth +
                            " > /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    const auto read = imu::sim::readMagTruthFile(truth);
    EXPECT_TRUE(read.ok()) << read.error();
    imu::quat::Vec3<double> f = imu::quat::Vec3<double>::Zero();
    if (read) f = read->earthFieldNedUt;
    return f;
}

TEST(LogSitl, HostEkfAgreesWithTheFirmwareOnTheDemoMotions) {
    // The log starts while the firmware runs. With MAG_F = 0 the reference is learned from the
    // data at start, and with the uncalibrated magnetometer of the simulation (tumble, drive)
    // what is learned depends on the attitude at that moment: a host that starts later can keep
    // a different north. (From boot the two are equal: tests/sitl SitlHostEkf.) So, like a user
    // who entered the WMM field, the test sets MAG_F/MAG_INC: both filters restart at that
    // parameter change (the host where the PARAM_VALUE echo is in the log) against the same
    // fixed reference. 921600 baud, 100 Hz streams: no RAW_IMU may be lost.
    imu::test::TempDir fieldDir;
    const auto field = simulatedField(fieldDir);
    const double fieldUt = field.norm();
    const double inclinationDeg =
        imu::units::radToDeg(std::atan2(field[2], std::hypot(field[0], field[1])));
    std::printf("simulated field %.2f uT, inclination %.2f deg\n", fieldUt, inclinationDeg);
    ASSERT_GT(fieldUt, 10.0);
    const std::vector<ParamToSet> sets{{"MAG_INC", float(inclinationDeg)},
                                       {"MAG_F", float(fieldUt)}};
    for (const char* motion : {"static", "ratetable", "tumble", "drive"}) {
        Sitl sitl({"--motion", motion, "--speed", "5", "--duration", "40"});
        ASSERT_GT(sitl.port(), 0);
        imu::test::TempDir dir;
        record(sitl.port(), dir.file("m.tlog"), 12.0, sets);
        std::string error;
        const auto file = TlogFile::open(dir.file("m.tlog"), error);
        ASSERT_TRUE(file) << error;
        HostEkfOptions options;
        options.settleS = 5.0;
        const auto r = runHostEkf(*file, options);
        std::printf(
            "%-9s %6llu samples, %llu gaps, params %d (+%llu changes): all RMS %.4f max %.4f deg; "
            "after 5 s RMS %.4f max %.4f deg\n",
            motion, static_cast<unsigned long long>(r.rawSamples),
            static_cast<unsigned long long>(r.gaps), r.parameters.seen,
            static_cast<unsigned long long>(r.parameterChanges), r.all.rmsDeg, r.all.maxDeg,
            r.settled.rmsDeg, r.settled.maxDeg);
        EXPECT_EQ(r.gaps, 0u) << motion;
        EXPECT_GE(r.parameterChanges, 2u) << motion;
        EXPECT_GT(r.settled.compared, 1000u) << motion;
        // The README: within 0.05 deg once MAG_F is set, RMS below 0.012 deg.
        EXPECT_LT(r.settled.maxDeg, 0.05) << motion;
        EXPECT_LT(r.settled.rmsDeg, 0.012) << motion;
    }
}

TEST(LogSitl, CliRecordExportReplay) {
    Sitl sitl({"--motion", "tumble"});
    ASSERT_GT(sitl.port(), 0);
    imu::test::TempDir dir;
    const std::string cli = IMU_CLI_PATH;
    const std::string log = dir.file("cli.tlog");
    auto run = [](const std::string& cmd) { return std::system((cmd + " > /dev/null").c_str()); };
    ASSERT_EQ(run(cli + " record tcp:127.0.0.1:" + std::to_string(sitl.port()) + " --out " + log +
                  " --duration 2"),
              0);
    ASSERT_EQ(run(cli + " export " + log + " --csv " + dir.file("csv") + " --gpx " +
                  dir.file("t.gpx") + " --from 0.5 --to 1.5"),
              0);
    EXPECT_TRUE(std::filesystem::exists(dir.file("csv/RAW_IMU.csv")));
    EXPECT_TRUE(std::filesystem::exists(dir.file("t.gpx")));
    ASSERT_EQ(run(cli + " replay " + log + " --out " + dir.file("att.csv") + " --frame enu"), 0);
    const std::string att = imu::test::readText(dir.file("att.csv"));
    EXPECT_EQ(att.rfind("t,qw,qx,qy,qz,roll,pitch,yaw", 0), 0u) << att.substr(0, 80);
    EXPECT_NE(run(cli + " export " + dir.file("missing.tlog")), 0);
    EXPECT_NE(run(cli + " replay " + log), 0);  // --out missing
}

}  // namespace
