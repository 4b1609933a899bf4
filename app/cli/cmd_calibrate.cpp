// imustation-cli calibrate SPEC --out cal.json [--write]: the GUI wizard's guided magnetometer
// calibration, headless. The live session (coverage, hints, spikes, progress), the choice of S/B
// by quality, the JSON and the verified write-back are the wizard's own (core/calibration,
// core/vehicle); this file only prints them and waits.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <string>
#include <thread>
#include <vector>

#include "args.hpp"
#include "calibration/cal_json.hpp"
#include "calibration/live_session.hpp"
#include "calibration/scale_bias_choice.hpp"
#include "command.hpp"
#include "geo/date.hpp"
#include "geo/wmm.hpp"
#include "live_link.hpp"
#include "magcal_text.hpp"
#include "math/units.hpp"
#include "vehicle/calibration_feed.hpp"
#include "vehicle/calibration_writeback.hpp"
#include "vehicle/clock.hpp"
#include "vehicle/mavlink_calibration_transport.hpp"

namespace {

using namespace imu::cli;
namespace cal = imu::calibration;
namespace veh = imu::vehicle;

const char* kUsage =
    "usage: imustation-cli calibrate SPEC --out CAL.json [--write [--force]] [--duration S]\n"
    "                                 [--lat DEG --lon DEG [--alt M] [--date YYYY-MM-DD] | --gps]\n"
    "                                 [--choose paper|paper-symmetric|diagonal] [--timeout S]\n"
    "The guided magnetometer calibration of the GUI wizard, on a terminal: turn the board\n"
    "slowly through full rounds in every orientation while it collects RAW_IMU. Once a second\n"
    "it prints the progress, the coverage of the sphere of field directions, the samples\n"
    "(spikes and overflows rejected), what blocks completion and which way to turn next. It\n"
    "ends when the fit is good (progress 100 %) or after --duration S (default 120), prints\n"
    "both methods' S/B with their quality figures and writes CAL.json (the wizard's export).\n"
    "  --write       write the chosen S/B to the device (MAG_SX..MAG_BZ): each PARAM_SET\n"
    "                confirmed by its echo, stored, read back; the old values return on failure.\n"
    "                Refused when the verdict is not good, unless --force.\n"
    "  --choose SRC  the S/B to write (default: the passing option with the lowest predicted\n"
    "                heading error, as the wizard preselects)\n"
    "  --lat/--lon/--alt/--date  where the board is: checks the field against the WMM (date:\n"
    "                today by default); --gps takes the device's GPS fix instead\n"
    "  --timeout S   wait at most S seconds for the link (default 10)\n"
    "Exit codes: 0 the verdict is good (and, with --write, the new values are stored); 1 it is\n"
    "not, or the write-back failed (the device state is printed); 2 usage; 3 CAL.json cannot be\n"
    "written; 4 no link, or no RAW_IMU arriving.\n";

volatile std::sig_atomic_t gStop = 0;
void onSignal(int) {
    gStop = 1;
}

int fail(int code, const std::string& message) {
    return imu::cli::fail("calibrate", code, message);
}

std::string todayUtc() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[16];
    std::strftime(buf, sizeof buf, "%Y-%m-%d", &tm);
    return buf;
}

void printProgress(double t, const cal::LiveCalibrationSession& session, std::uint64_t lost) {
    const cal::LiveStatus st = session.status();
    std::printf(
        "%5.1fs progress %3.0f %%  coverage %3.0f %% (%d/%d)  samples %zu accepted, %zu spikes, "
        "%zu overflow, %llu lost  %.0f Hz\n",
        t, st.progress, st.coveredFraction * 100, st.coveredCells, st.cellCount, st.accepted,
        st.spikes, st.overflow, static_cast<unsigned long long>(lost), st.rateHz);
    if (st.paused) {
        std::printf(
            "       link lost - paused: no RAW_IMU for over %.0f s; nothing collected is "
            "lost\n",
            veh::CalibrationFeed::kStaleAfterS);
    } else {
        const cal::LiveBlocker b = session.blocker(st);
        if (b.verdict)
            std::printf("       not complete: %s - %s\n", cal::toString(*b.verdict), b.why.c_str());
        if (!st.hint.empty()) std::printf("       next: %s\n", st.hint.c_str());
    }
    for (const auto& w : st.warnings) std::printf("       warning: %s\n", w.text.c_str());
    std::fflush(stdout);
}

int writeBack(LiveLink& link, const cal::ScaleBias& sb) {
    veh::MavlinkCalibrationTransport transport(link.source());
    veh::CalibrationWriteback writeback(transport);
    veh::WritebackFeed feed;
    feed.skipCurrent(link.vehicle().state().snapshot());
    std::printf("writing S = %.4f %.4f %.4f, B = %.2f %.2f %.2f uT\n", sb.scale.x(), sb.scale.y(),
                sb.scale.z(), sb.offset.x(), sb.offset.y(), sb.offset.z());
    writeback.start(sb, veh::monotonicSeconds());
    veh::WritebackPhase shown = veh::WritebackPhase::Idle;
    while (writeback.busy()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (gStop) writeback.cancel(veh::monotonicSeconds());
        feed.feed(link.vehicle().state().snapshot(), writeback);
        writeback.tick(veh::monotonicSeconds());
        if (writeback.outcome().phase != shown && writeback.busy()) {
            shown = writeback.outcome().phase;
            std::printf("  %s\n", veh::toString(shown));
            std::fflush(stdout);
        }
    }
    const veh::WritebackOutcome& o = writeback.outcome();
    std::printf("  %-7s %10s %10s %10s  %s\n", "param", "previous", "requested", "device", "holds");
    for (const auto& p : o.params) {
        char prev[24] = "?", dev[24] = "-";
        if (p.previousKnown) std::snprintf(prev, sizeof prev, "%.6g", p.previous);
        if (p.device) std::snprintf(dev, sizeof dev, "%.6g", *p.device);
        std::printf("  %-7s %10s %10.6g %10s  %s\n", p.name.c_str(), prev, p.requested, dev,
                    veh::toString(p.holds));
    }
    std::printf("write-back: %s\n", o.message.c_str());
    return o.success ? kExitOk : kExitFailure;
}

int runCalibrate(const std::vector<std::string>& argv) {
    Args args(argv,
              {"out", "duration", "timeout", "lat", "lon", "alt", "date", "model-dir", "choose"},
              {"write", "force", "gps"});
    const double duration = args.number("duration", 120);
    const double timeout = args.number("timeout", 10);
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (args.positional().size() != 1) return fail(kExitUsage, "expected one link SPEC");
    if (!args.has("out")) return fail(kExitUsage, "--out CAL.json is required");
    if (duration <= 0 || timeout <= 0) return fail(kExitUsage, "--duration/--timeout must be > 0");
    if (args.has("force") && !args.has("write")) return fail(kExitUsage, "--force needs --write");
    if (args.has("gps") && (args.has("lat") || args.has("lon")))
        return fail(kExitUsage, "--gps and --lat/--lon exclude each other");
    std::optional<cal::ScaleBiasSource> forced;
    if (args.has("choose")) {
        forced = cal::parseScaleBiasSource(*args.value("choose"));
        if (!forced)
            return fail(kExitUsage, "--choose '" + *args.value("choose") +
                                        "': use paper, paper-symmetric or diagonal");
    }
    const std::string date = todayUtc();
    cal::LiveSessionSettings settings;
    std::optional<cal::CalibrationLocation> location;
    std::string error;
    if (const int code = expectedFieldFromArgs(args, date, settings.expected, error);
        code != kExitOk)
        return fail(code, error);
    if (settings.expected)
        location = cal::CalibrationLocation{args.number("lat", 0), args.number("lon", 0),
                                            args.number("alt", 0)};

    LiveLink link;
    if (const int code = link.open(args.positional()[0], timeout, error); code != kExitOk)
        return fail(code, error);
    std::printf("calibrating on %s\n", link.description().c_str());
    if (args.has("gps")) {
        const auto s = link.vehicle().state().snapshot();
        if (s.lastFixAt < 0) {
            // A fix takes a moment after the link opens.
            const double until = veh::monotonicSeconds() + timeout;
            while (link.vehicle().state().snapshot().lastFixAt < 0 &&
                   veh::monotonicSeconds() < until)
                std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        const auto fix = link.vehicle().state().snapshot();
        if (fix.lastFixAt < 0) return fail(kExitNoLink, "--gps: no GPS fix from the device");
        location =
            cal::CalibrationLocation{fix.lastFix.latDeg, fix.lastFix.lonDeg, fix.lastFix.altM};
        const auto d = imu::geo::parseIsoDate(date);
        const auto field = imu::geo::magneticField(
            imu::geo::GeodeticPosition{location->latDeg, location->lonDeg, location->altM}, *d);
        if (!field) return fail(kExitInput, "WMM: " + field.error());
        settings.expected = cal::ExpectedField{field->totalNt * 1e-3, field->inclinationRad};
    }
    if (settings.expected)
        std::printf("expected field (WMM): F = %.1f uT, I = %.1f deg\n",
                    settings.expected->totalMicroTesla,
                    imu::units::radToDeg(settings.expected->inclinationRad));
    std::printf("turn the board slowly through full rounds in every orientation\n");
    std::fflush(stdout);

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    cal::LiveCalibrationSession session(settings);
    const auto& tap = link.vehicle().rawImuTap();
    const double start = veh::monotonicSeconds();
    veh::CalibrationFeed feed;
    feed.start(tap, start);
    double nextPrint = start + 1;
    while (!gStop && session.progress() < 100 && veh::monotonicSeconds() - start < duration) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        const double now = veh::monotonicSeconds();
        feed.pump(tap, session, now);
        if (now >= nextPrint) {
            nextPrint += 1;
            printProgress(now - start, session, feed.lost());
        }
    }
    printProgress(veh::monotonicSeconds() - start, session, feed.lost());
    if (session.samples().mag.empty())
        return fail(kExitNoLink, "no RAW_IMU arrived from " + link.description());
    std::printf("collection %s after %.1f s\n\n",
                session.progress() >= 100 ? "complete"
                : gStop                   ? "stopped"
                                          : "timed out",
                veh::monotonicSeconds() - start);

    const cal::MagCalReport report = session.finish();
    printMagCalReport(report, settings.expected, 0);
    const cal::ScaleBiasChoice choice = cal::chooseByQuality(report, settings.quality);
    printScaleBiasChoice(choice);
    const cal::ScaleBiasSource chosen = forced.value_or(choice.preselected);

    cal::CalibrationFile file = cal::makeCalibrationFile(report, session.samples(), chosen);
    file.location = location;
    file.wmm = settings.expected;
    file.date = date;
    const cal::ScaleBias& sb = file.chosen;
    std::printf("chosen (%s): S = %.4f %.4f %.4f, B = %.2f %.2f %.2f uT\n", cal::toString(chosen),
                sb.scale.x(), sb.scale.y(), sb.scale.z(), sb.offset.x(), sb.offset.y(),
                sb.offset.z());
    if (!cal::writeCalibrationJsonFile(file, *args.value("out"), &error))
        return fail(kExitInput, error);
    std::printf("wrote %s (%zu samples)\n", args.value("out")->c_str(),
                session.samples().mag.size());
    std::fflush(stdout);

    if (!args.has("write")) return report.good() ? kExitOk : kExitFailure;
    if (!report.good() && !args.has("force"))
        return fail(kExitFailure, std::string("verdict ") + cal::toString(report.verdict) +
                                      ": nothing written (--force writes anyway)");
    const int code = writeBack(link, sb);
    return code != kExitOk ? code : report.good() ? kExitOk : kExitFailure;
}

const imu::cli::Registration reg{"calibrate",
                                 "Guided magnetometer calibration on a live link (headless)",
                                 kUsage, &runCalibrate};

}  // namespace
