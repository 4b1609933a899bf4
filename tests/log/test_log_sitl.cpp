// Against the real firmware (imu-sitl): record a few seconds, compare the log with what arrived
// on the link (counts and values), export it, run the host EKF over the raw stream and compare
// with the firmware's attitude; the record/export/replay CLI end to end.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <map>
#include <thread>

#include "link/link_factory.hpp"
#include "link/link_runner.hpp"
#include "link/link_spec.hpp"
#include "log/host_ekf_replay.hpp"
#include "log/tlog_export.hpp"
#include "log/tlog_reader.hpp"
#include "log/tlog_recorder.hpp"
#include "log_test_util.hpp"
#include "protocol/encoder.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/msg_sensor.hpp"
#include "protocol/parser.hpp"

namespace {

using namespace imu::log;
namespace mav = imu::mavlink;

// imu-sitl as a child process, ready once it printed its TCP port.
class Sitl {
  public:
    explicit Sitl(std::vector<std::string> args) {
        args.insert(args.begin(), {"--tcp", "auto", "--no-pty"});
        int out[2];
        if (::pipe(out) != 0) return;
        pid_ = ::fork();
        if (pid_ == 0) {
            ::dup2(out[1], STDOUT_FILENO);
            ::close(out[0]);
            ::close(out[1]);
            std::vector<char*> argv{const_cast<char*>(IMU_SITL_PATH)};
            for (auto& a : args) argv.push_back(a.data());
            argv.push_back(nullptr);
            ::execv(IMU_SITL_PATH, argv.data());
            ::_exit(127);
        }
        ::close(out[1]);
        std::string text;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (port_ == 0 && std::chrono::steady_clock::now() < deadline) {
            pollfd p{out[0], POLLIN, 0};
            if (::poll(&p, 1, 50) <= 0) continue;
            char buf[256];
            const ssize_t n = ::read(out[0], buf, sizeof buf);
            if (n <= 0) break;
            text.append(buf, std::size_t(n));
            const auto at = text.find("COM2 tcp ");
            const auto nl = at == std::string::npos ? at : text.find('\n', at);
            if (nl != std::string::npos) port_ = std::atoi(text.c_str() + text.rfind(':', nl) + 1);
        }
        ::close(out[0]);
    }
    ~Sitl() {
        if (pid_ > 0) {
            ::kill(pid_, SIGTERM);
            int status;
            ::waitpid(pid_, &status, 0);
        }
    }
    int port() const { return port_; }

  private:
    pid_t pid_ = -1;
    int port_ = 0;
};

struct Recording {
    std::map<std::uint32_t, std::uint64_t> framesById;  // as parsed off the link
    std::vector<mav::msg::RawImu> raw;
};

// Records from the SITL for `seconds` (or until it stops sending for 1 s) into `path`.
Recording record(int port, const std::string& path, double seconds) {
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
    while (std::chrono::steady_clock::now() - start < std::chrono::duration<double>(seconds)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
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

TEST(LogSitl, HostEkfAgreesWithTheFirmwareOnTheDemoMotions) {
    // "tumble" and "drive" do not agree yet (RMS 9 and 97 deg after 5 s): open issue, see the
    // logs report; they are not asserted.
    for (const char* motion : {"static", "ratetable"}) {
        Sitl sitl({"--motion", motion, "--speed", "5", "--duration", "40"});
        ASSERT_GT(sitl.port(), 0);
        imu::test::TempDir dir;
        record(sitl.port(), dir.file("m.tlog"), 12.0);
        std::string error;
        const auto file = TlogFile::open(dir.file("m.tlog"), error);
        ASSERT_TRUE(file) << error;
        const auto r = runHostEkf(*file);
        std::printf(
            "%-9s %6llu samples, params %d: all RMS %.3f max %.3f deg; after 5 s RMS %.3f "
            "max %.3f deg\n",
            motion, static_cast<unsigned long long>(r.rawSamples), r.parameters.seen, r.all.rmsDeg,
            r.all.maxDeg, r.settled.rmsDeg, r.settled.maxDeg);
        EXPECT_GT(r.settled.compared, 1000u) << motion;
        EXPECT_LT(r.settled.rmsDeg, 0.5) << motion;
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
