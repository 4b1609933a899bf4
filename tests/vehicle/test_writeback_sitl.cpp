// The guided calibration against imu-sitl over TCP: collect RAW_IMU of the tumble motion in the
// live session until it reaches 100, write the diagonal S/B back with the verified write-back,
// restart imu-sitl on the same storage file and read the six parameters again.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "../support/sim_truth.hpp"
#include "calibration/cal_json.hpp"
#include "calibration/live_session.hpp"
#include "sitl_client.hpp"
#include "vehicle/calibration_writeback.hpp"
#include "vehicle/clock.hpp"

using namespace imu;
using namespace imu::test;
using namespace std::chrono_literals;
namespace msg = imu::mavlink::msg;

namespace {

class TcpTransport : public vehicle::CalibrationTransport {
  public:
    explicit TcpTransport(MavClient& c) : c_(c) {}
    void sendParamRead(const std::string& name) override { c_.send(paramRead(name.c_str())); }
    void sendParamSet(const std::string& name, float value) override {
        c_.send(paramSet(name.c_str(), value));
    }
    void sendStorageWrite() override { c_.send(command(mavlink::MAV_CMD_PREFLIGHT_STORAGE, 1)); }

  private:
    MavClient& c_;
};

void feed(vehicle::CalibrationWriteback& w, const mavlink::Frame& f) {
    const double now = vehicle::monotonicSeconds();
    if (auto p = f.as<msg::ParamValue>())
        w.onParamValue({std::string(mavlink::textOf(p->paramId)), p->paramValue, p->paramType,
                        p->paramCount, p->paramIndex},
                       now);
    if (auto a = f.as<msg::CommandAck>()) w.onCommandAck({a->command, a->result, 0}, now);
    w.tick(now);
}

}  // namespace

TEST(WritebackSitl, TumbleCalibrationWrittenStoredAndSurvivesARestart) {
    const std::string storage = tempPath("calwizard_params.bin");
    const std::string truthPath = tempPath("calwizard_truth.json");
    calibration::ScaleBias chosen;
    {
        SitlProcess sitl({"--tcp", "auto", "--no-pty", "--speed", "0", "--motion", "tumble",
                          "--storage", storage, "--truth-out", truthPath});
        ASSERT_TRUE(sitl.started());
        auto c = MavClient::tcp(sitl.tcpPort());
        ASSERT_TRUE(c.ok());

        calibration::LiveCalibrationSession session;
        std::size_t rawImu = 0;
        c.readUntil(60s, [&](const mavlink::Frame& f) {
            if (auto r = f.as<msg::RawImu>()) {
                ++rawImu;
                session.addRawImu(static_cast<double>(r->timeUsec) * 1e-6,
                                  {r->xmag, r->ymag, r->zmag}, {r->xacc, r->yacc, r->zacc});
            }
            return session.progress() >= 100;
        });
        const auto status = session.status();
        std::printf("sitl tumble: %zu RAW_IMU, progress %.0f, coverage %.0f %%, hint '%s'\n",
                    rawImu, status.progress, 100 * status.coveredFraction, status.hint.c_str());
        ASSERT_GE(session.progress(), 100.0);
        const calibration::MagCalReport report = session.finish();
        ASSERT_TRUE(report.good());
        chosen = calibration::chooseScaleBias(report, calibration::ScaleBiasSource::Diagonal);

        // Against the simulator's distortions.
        const auto truth = testing_support::readTrueScaleBias(truthPath);
        ASSERT_TRUE(truth) << truthPath;
        for (int i = 0; i < 3; ++i) {
            const double trueS = truth->scale[i];
            const double trueB = truth->offset[i];
            const double sErr = std::abs(chosen.scale[i] - trueS) / trueS;
            const double bErr = std::abs(chosen.offset[i] - trueB) / truth->fieldUt;
            std::printf(
                "  axis %d: S %.4f (truth %.4f, %.2f %%), B %.3f uT (truth %.3f, %.2f %% of F)\n",
                i, chosen.scale[i], trueS, 100 * sErr, chosen.offset[i], trueB, 100 * bErr);
            // The README: S within 0.13-0.48 %, B within 0.02-0.15 % of F (at --speed 0 from
            // boot the stream, and so the fit, is the same on every run).
            EXPECT_LT(sErr, 0.00485);
            EXPECT_LT(bErr, 0.00155);
        }

        TcpTransport transport(c);
        vehicle::CalibrationWriteback writeback(transport);
        writeback.start(chosen, vehicle::monotonicSeconds());
        c.readUntil(20s, [&](const mavlink::Frame& f) {
            feed(writeback, f);
            return !writeback.busy();
        });
        const auto& o = writeback.outcome();
        std::printf("write-back: %s\n", o.message.c_str());
        ASSERT_TRUE(o.success) << o.message;
        EXPECT_EQ(sitl.stop(), 0);
    }
    {
        SitlProcess sitl({"--tcp", "auto", "--no-pty", "--speed", "2", "--storage", storage});
        ASSERT_TRUE(sitl.started());
        auto c = MavClient::tcp(sitl.tcpPort());
        ASSERT_TRUE(c.ok());
        for (std::size_t i = 0; i < vehicle::kMagCalParamCount; ++i) {
            const char* name = vehicle::kMagCalParamNames[i];
            const float want = static_cast<float>(i < 3 ? chosen.scale[static_cast<int>(i)]
                                                        : chosen.offset[static_cast<int>(i) - 3]);
            msg::ParamValue v;
            bool got = false;
            for (int tries = 0; tries < 3 && !got; ++tries) {
                ASSERT_TRUE(c.send(paramRead(name)));
                got = c.waitFor<msg::ParamValue>(
                    2s,
                    [&](const msg::ParamValue& p) { return mavlink::textOf(p.paramId) == name; },
                    &v);
            }
            ASSERT_TRUE(got) << name;
            std::printf("after restart: %s = %.6g (written %.6g)\n", name, v.paramValue, want);
            EXPECT_FLOAT_EQ(v.paramValue, want) << name;
        }
    }
    ::unlink(storage.c_str());
    ::unlink(truthPath.c_str());
}
