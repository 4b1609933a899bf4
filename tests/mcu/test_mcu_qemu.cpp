// The firmware image for QEMU's mps2-an385 (Cortex-M3), run by scripts/firmware-qemu with COM2
// on TCP; the stream is read with the project's codec (core/protocol Parser via MavClient).
// Each run waits for the client (--wait) so the boot messages are seen too.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <string>

#include "sitl_client.hpp"

namespace imu::test {
namespace {

using namespace std::chrono_literals;
using namespace mavlink;

#ifdef IMU_FIRMWARE_QEMU_ELF
#define IMU_NEED_QEMU()
std::vector<std::string> qemuArgs(std::vector<std::string> extra) {
    std::vector<std::string> args{"--tcp",  "auto",  "--no-pty",
                                  "--wait", "--elf", IMU_FIRMWARE_QEMU_ELF};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}
#else
#define IMU_NEED_QEMU() \
    GTEST_SKIP() << "arm-none-eabi toolchain or qemu-system-arm absent (run scripts/bootstrap)"
std::vector<std::string> qemuArgs(std::vector<std::string>) {
    return {};
}
#endif

std::string text(const msg::Statustext& s) {
    return std::string(s.text.data(), strnlen(s.text.data(), s.text.size()));
}
std::string name(const msg::NamedValueInt& n) {
    return std::string(n.valueName.data(), strnlen(n.valueName.data(), n.valueName.size()));
}

TEST(McuQemu, StreamsValidFramesWithAttitudeAt100HzAndInstructionCounts) {
    IMU_NEED_QEMU();
    SitlProcess qemu(qemuArgs({"--motion", "tumble"}));
    ASSERT_TRUE(qemu.started()) << "scripts/firmware-qemu did not report its port";
    MavClient c = MavClient::tcp(qemu.tcpPort());
    ASSERT_TRUE(c.ok());
    std::map<std::uint32_t, int> counts;
    std::vector<std::string> texts;
    std::map<std::string, std::int32_t> named;
    std::uint32_t lastAttMs = 0;
    int attitudes = 0, missing = 0, repeated = 0;
    std::uint16_t load = 0, streamDropped = 0;
    bool statusAfterLast = false, skipsAfterLast = false;
    // 3 s of virtual time; the wall time it takes depends on the load of the machine. Then up to
    // the next SYS_STATUS and CYC_SKIP, whose counts cover every cycle before them.
    c.readUntil(30s, [&](const Frame& f) {
        ++counts[f.msgid];
        if (auto a = f.as<msg::Attitude>()) {
            // A skipped cycle restarts the 10 ms grid from the late one: floor(gap / 10) - 1.
            if (attitudes > 0 && attitudes < 300) {
                const std::uint32_t gap = a->timeBootMs - lastAttMs;
                if (gap < 10)
                    ++repeated;
                else
                    missing += static_cast<int>(gap / 10) - 1;
            }
            lastAttMs = a->timeBootMs;
            ++attitudes;
        } else if (auto s = f.as<msg::Statustext>()) {
            texts.push_back(text(*s));
        } else if (auto n = f.as<msg::NamedValueInt>()) {
            named[name(*n)] = n->value;
            if (name(*n) == "CYC_SKIP") skipsAfterLast = attitudes >= 300;
        } else if (auto st = f.as<msg::SysStatus>()) {
            load = st->load;
            streamDropped = st->errorsCount4;
            statusAfterLast = attitudes >= 300;
        }
        return statusAfterLast && skipsAfterLast;
    });
    EXPECT_EQ(c.stats().badChecksums, 0u);
    EXPECT_EQ(c.stats().unknownMessages, 0u);
    EXPECT_EQ(c.stats().bytesDiscarded, 0u);
    ASSERT_GE(attitudes, 300) << "ATTITUDE frames in 30 s";
    ASSERT_TRUE(statusAfterLast && skipsAfterLast)
        << "no SYS_STATUS and CYC_SKIP after the 300th ATTITUDE";
    // 100 Hz of virtual time: one frame every 10 ms of time_boot_ms. Under QEMU's -icount
    // sleep=on the virtual clock runs on while the host does not schedule QEMU, so on a busy host
    // the loop comes back late and skips cycles (CYC_SKIP), or QEMU's socket drains late and the
    // UART is full, so telemetry is dropped (SYS_STATUS errors_count4). Every ATTITUDE missing
    // must be one of those; an idle machine loses none.
    const int skipped = named["CYC_SKIP"];
    EXPECT_EQ(repeated, 0) << "ATTITUDE frames less than 10 ms apart";
    EXPECT_LE(missing, static_cast<int>(streamDropped) + skipped)
        << "ATTITUDE frames lost without being counted";
    EXPECT_LT(missing, 30) << "a tenth of the stream lost";
    EXPECT_GE(counts[msg::Heartbeat::id], 2);
    EXPECT_NEAR(counts[msg::RawImu::id], attitudes, 1 + streamDropped);  // stopped mid-cycle
    // Boot messages (the client was there from the start) and the icount self-check.
    bool banner = false, icountOk = false, sensorsOk = false;
    for (const auto& t : texts) {
        banner = banner || t.rfind("imu-fw", 0) == 0;
        sensorsOk = sensorsOk || t == "HMC5883L ok";
        if (t.rfind("icount check: 100000 insn loop = ", 0) == 0) {
            const long v = std::atol(t.c_str() + 33);
            icountOk = v >= 100000 && v <= 100400;
        }
    }
    EXPECT_TRUE(banner);
    EXPECT_TRUE(sensorsOk);
    EXPECT_TRUE(icountOk) << "QEMU does not count instructions (-icount shift=0)";
    ASSERT_TRUE(named.count("EKF_INSN") && named.count("CYC_INSN"));
    EXPECT_GT(named["EKF_INSN"], 10000);
    EXPECT_GE(named["CYC_INSN"], named["EKF_INSN"]);
    EXPECT_LE(named["CYC_INSN"], 720000) << "a cycle must fit 10 ms at 72 MHz";
    EXPECT_GT(load, 0);
    EXPECT_LT(load, 1000);
    std::printf(
        "EKF_INSN %d, CYC_INSN %d, load %u per mille of 72 MHz, STACK_MAX %d B; "
        "%d ATTITUDE of 300 missing, %u telemetry frames dropped, %d cycles skipped\n",
        named["EKF_INSN"], named["CYC_INSN"], load, named["STACK_MAX"], missing, streamDropped,
        skipped);
}

TEST(McuQemu, ParameterListAnswered) {
    IMU_NEED_QEMU();
    SitlProcess qemu(qemuArgs({}));
    ASSERT_TRUE(qemu.started());
    MavClient c = MavClient::tcp(qemu.tcpPort());
    ASSERT_TRUE(c.ok());
    msg::ParamRequestList list;
    list.targetSystem = 1;
    list.targetComponent = 1;
    ASSERT_TRUE(c.send(list));
    std::set<int> seen;
    int count = -1;
    c.readUntil(5s, [&](const Frame& f) {
        if (auto p = f.as<msg::ParamValue>()) {
            seen.insert(p->paramIndex);
            count = p->paramCount;
        }
        return count > 0 && static_cast<int>(seen.size()) == count;
    });
    EXPECT_EQ(count, 21);
    EXPECT_EQ(static_cast<int>(seen.size()), count);
    EXPECT_EQ(c.stats().badChecksums, 0u);
}

TEST(McuQemu, StoredParameterSurvivesRestartWithTheFlashFile) {
    IMU_NEED_QEMU();
    const std::string storage = tempPath("mcu_flash.bin");
    {
        SitlProcess qemu(qemuArgs({"--storage", storage}));
        ASSERT_TRUE(qemu.started());
        MavClient c = MavClient::tcp(qemu.tcpPort());
        ASSERT_TRUE(c.ok());
        ASSERT_TRUE(c.send(paramSet("MAG_DEC", -1.75f)));
        ASSERT_TRUE(c.waitFor<msg::ParamValue>(5s, [](const msg::ParamValue& p) {
            return std::string(p.paramId.data(), strnlen(p.paramId.data(), 16)) == "MAG_DEC" &&
                   p.paramValue == -1.75f;
        }));
        ASSERT_TRUE(c.send(command(MAV_CMD_PREFLIGHT_STORAGE, 1)));
        ASSERT_TRUE(c.waitFor<msg::CommandAck>(5s, [](const msg::CommandAck& a) {
            return a.command == MAV_CMD_PREFLIGHT_STORAGE && a.result == MAV_RESULT_ACCEPTED;
        }));
        qemu.stop();
    }
    {
        SitlProcess qemu(qemuArgs({"--storage", storage}));
        ASSERT_TRUE(qemu.started());
        MavClient c = MavClient::tcp(qemu.tcpPort());
        ASSERT_TRUE(c.ok());
        EXPECT_TRUE(c.waitFor<msg::Statustext>(
            5s, [](const msg::Statustext& s) { return text(s).rfind("params loaded: ", 0) == 0; }));
        ASSERT_TRUE(c.send(paramRead("MAG_DEC")));
        msg::ParamValue v;
        ASSERT_TRUE(c.waitFor<msg::ParamValue>(
            5s,
            [](const msg::ParamValue& p) {
                return std::string(p.paramId.data(), strnlen(p.paramId.data(), 16)) == "MAG_DEC";
            },
            &v));
        EXPECT_EQ(v.paramValue, -1.75f);
    }
    std::remove(storage.c_str());
}

// A fault makes the firmware record its cause and reset; the next boot says what happened.
void expectResetReported(const char* hook, const std::string& expected, std::chrono::seconds wait) {
    SitlProcess qemu(qemuArgs({hook, "1"}));
    ASSERT_TRUE(qemu.started());
    MavClient c = MavClient::tcp(qemu.tcpPort());
    ASSERT_TRUE(c.ok());
    int banners = 0;
    std::string report;
    c.readUntil(wait, [&](const Frame& f) {
        if (auto s = f.as<msg::Statustext>()) {
            if (text(*s).rfind("imu-fw", 0) == 0) ++banners;
            if (text(*s).rfind("reset by ", 0) == 0) report = text(*s);
        }
        return !report.empty();
    });
    EXPECT_EQ(banners, 2) << "booted twice";
    EXPECT_EQ(report.substr(0, expected.size()), expected) << report;
    EXPECT_EQ(c.stats().badChecksums, 0u);
}

TEST(McuQemu, HardFaultReportedOnTheNextBoot) {
    IMU_NEED_QEMU();
    // A load from unmapped memory: a precise bus fault (CFSR PRECISERR | BFARVALID), escalated.
    expectResetReported("--fault-at", "reset by HardFault pc=0x", 30s);
}

TEST(McuQemu, WatchdogResetReportedOnTheNextBoot) {
    IMU_NEED_QEMU();
    // The loop stops feeding the watchdog; 0.5 s of busy virtual time takes a few wall seconds.
    expectResetReported("--hang-at", "reset by watchdog", 60s);
}

}  // namespace
}  // namespace imu::test
