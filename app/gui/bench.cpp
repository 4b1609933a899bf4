#include "bench.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "io/resident_memory.hpp"
#include "ui/attitude_view_3d.hpp"
#include "ui/main_window.hpp"
#include "ui/plot_panel.hpp"
#include "ui/sitl_launcher.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"
#include "vehicle/synthetic_source.hpp"

namespace imu::app {
namespace {

// Samples kept per plot series: 60 s at 1 kHz, the Vehicle's default.
constexpr std::size_t kSeriesCapacity = 60000;

double cpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_utime.tv_sec + u.ru_utime.tv_usec * 1e-6 + u.ru_stime.tv_sec +
           u.ru_stime.tv_usec * 1e-6;
}

// CPU seconds per thread name (from /proc/self/task), numbered threads ("llvmpipe-3") pooled.
std::map<std::string, double> cpuByThread() {
    std::map<std::string, double> out;
    const double tick = double(sysconf(_SC_CLK_TCK));
    for (const QString& tid :
         QDir(QStringLiteral("/proc/self/task")).entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        std::ifstream in(QStringLiteral("/proc/self/task/%1/stat").arg(tid).toStdString());
        std::string line;
        if (!std::getline(in, line)) continue;
        const auto open = line.find('('), close = line.rfind(')');
        if (open == std::string::npos || close == std::string::npos) continue;
        std::string name = line.substr(open + 1, close - open - 1);
        while (!name.empty() && (std::isdigit(static_cast<unsigned char>(name.back())) ||
                                 name.back() == '-' || name.back() == ':'))
            name.pop_back();
        std::istringstream rest(line.substr(close + 2));
        std::string field;
        double utime = 0, stime = 0;
        for (int i = 3; i <= 15 && rest >> field; ++i) {
            if (i == 14) utime = std::stod(field);
            if (i == 15) stime = std::stod(field);
        }
        out[name] += (utime + stime) / tick;
    }
    return out;
}

// "imustation 40.1, llvmpipe 20.3, ...": % of one core per thread group, largest first.
std::string threadShares(const std::map<std::string, double>& before,
                         const std::map<std::string, double>& after, double wallS) {
    std::vector<std::pair<double, std::string>> shares;
    for (const auto& [name, s] : after) {
        const auto it = before.find(name);
        const double pct = (s - (it == before.end() ? 0 : it->second)) / wallS * 100;
        if (pct >= 0.5) shares.emplace_back(pct, name);
    }
    std::sort(shares.rbegin(), shares.rend());
    std::string text;
    char buf[96];
    for (const auto& [pct, name] : shares) {
        std::snprintf(buf, sizeof buf, "%s%s %.1f", text.empty() ? "" : ", ", name.c_str(), pct);
        text += buf;
    }
    return text;
}

// The 1-minute load average: the machine may be shared, so the CPU figures come with it.
double loadAverage() {
    std::ifstream in("/proc/loadavg");
    double load = -1;
    in >> load;
    return load;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(p / 100.0 * double(v.size())))];
}

// Runs the event loop as app.exec() would: sleeping until an event comes (a loop of
// processEvents(AllEvents, ms) returns at once when nothing is pending, and would measure itself
// spinning at 100 % of a core).
void waitFor(QApplication&, double seconds) {
    QEventLoop loop;
    QTimer::singleShot(int(seconds * 1000), &loop, &QEventLoop::quit);
    loop.exec();
}

struct Phase {
    const char* name;
    QString spec;
    bool show3d = true;
    bool showPlots = true;
    bool reportQueues = false;
};

// What could pile up while a stream runs: the series ring buffers, the status texts, the link's
// inbound queue (bytes it had to drop) and the process memory.
struct Queues {
    std::size_t largestSeries = 0, seriesSamples = 0, statusTexts = 0;
    unsigned long long linkDropped = 0, parserDiscarded = 0;
    double rssMb = 0;
};

Queues measureQueues(vehicle::Vehicle& vehicle, const vehicle::MavlinkTelemetrySource* link) {
    Queues q;
    for (const auto& name : vehicle.series().names()) {
        const std::size_t n = vehicle.series().size(name);
        q.largestSeries = std::max(q.largestSeries, n);
        q.seriesSamples += n;
    }
    q.statusTexts = vehicle.state().snapshot().statusTexts.size();
    if (link) {
        q.linkDropped = link->runnerCounters().inboundDropped;
        q.parserDiscarded = link->parserStats().bytesDiscarded;
    }
    q.rssMb = io::residentMegabytes();
    return q;
}

void printQueues(const char* when, const Queues& q, bool link) {
    std::printf(
        "    queues at %-5s largest series %6zu (ring of %zu), all series %7zu, status texts "
        "%3zu, RSS %6.1f MB",
        when, q.largestSeries, kSeriesCapacity, q.seriesSamples, q.statusTexts, q.rssMb);
    if (link)
        std::printf(", link inbound dropped %llu B, parser discarded %llu B", q.linkDropped,
                    q.parserDiscarded);
    std::printf("\n");
}

}  // namespace

int runBench(QApplication& app, double secondsPerPhase) {
    vehicle::Vehicle vehicle(kSeriesCapacity);
    const ui::SourceFactory links = ui::linkSourceFactory();
    vehicle::MavlinkTelemetrySource* link = nullptr;  // the current MAVLink source, if any
    ui::MainWindow window(
        vehicle,
        [&links, &link](const std::string& spec, vehicle::Vehicle& v,
                        std::string& error) -> std::unique_ptr<vehicle::TelemetrySource> {
            link = nullptr;
            if (spec.rfind("synthetic:", 0) == 0) {
                vehicle::SyntheticSettings s;
                s.rateHz = std::stod(spec.substr(10));
                return std::make_unique<vehicle::SyntheticSource>(v, s);
            }
            auto source = links(spec, v, error);
            link = dynamic_cast<vehicle::MavlinkTelemetrySource*>(source.get());
            return source;
        });
    window.show();
    waitFor(app, 0.5);  // the 3D view gets its GL context

    // The real stream: imu-sitl next to this binary (400 frames/s: ATTITUDE, ATTITUDE_QUATERNION,
    // RAW_IMU, SCALED_IMU at 100 Hz), if it is there.
    ui::SitlLauncher sitl;
    QString sitlSpec, error;
    const QString program = ui::SitlLauncher::locate(&error);
    if (!program.isEmpty() &&
        sitl.start(program, {QStringLiteral("--motion"), QStringLiteral("tumble")}, &error) &&
        sitl.waitReady(10000))
        sitlSpec = sitl.spec();
    else
        std::printf("imu-sitl phases skipped: %s\n", qPrintable(error));

    // The same stream with parts of the window hidden splits the CPU between the 3D view, the
    // plots and the rest (panels, Qt, the source thread).
    const QString s100 = QStringLiteral("synthetic:100");
    std::vector<Phase> phases = {
        {"idle (no stream)", QString()},
        {"synthetic 100 Hz", s100},
        {"synthetic, 3D hidden", s100, false, true},
        {"synthetic, plots hidden", s100, true, false},
        {"synthetic, both hidden", s100, false, false},
        {"synthetic 1 kHz", QStringLiteral("synthetic:1000"), true, true, true}};
    if (!sitlSpec.isEmpty()) {
        phases.push_back({"imu-sitl 100 Hz", sitlSpec, true, true, true});
        phases.push_back({"imu-sitl, 3D hidden", sitlSpec, false, true});
        phases.push_back({"imu-sitl, plots hidden", sitlSpec, true, false});
    }

    const QString renderer = window.view3d()->glRenderer();
    const bool software = renderer.contains(QLatin1String("llvmpipe"), Qt::CaseInsensitive) ||
                          renderer.contains(QLatin1String("softpipe"), Qt::CaseInsensitive);
    std::printf("imustation --bench: %.0f s per phase, display timer %d ms\n", secondsPerPhase,
                ui::MainWindow::kDisplayIntervalMs);
    std::printf("GL renderer: %s%s\n", renderer.isEmpty() ? "unknown" : qPrintable(renderer),
                software ? "  (SOFTWARE GL: the 3D figures are CPU rasterisation)" : "");
    std::printf("%-24s %8s %8s %8s %9s %9s %10s %10s %9s %9s %7s %9s %6s\n", "phase", "draw_p50",
                "draw_p90", "draw_p99", "frame_p50", "frame_p99", "replot_ms", "replot_%",
                "3d_upd/s", "3d_fps", "cpu_%", "msgs/s", "load");
    for (const Phase& phase : phases) {
        window.view3d()->setVisible(phase.show3d);
        for (ui::PlotPanel* p : window.plots())
            p->parentWidget()->setVisible(phase.showPlots);  // the dock
        if (phase.spec.isEmpty())
            window.disconnectSource();
        else if (!window.connectTo(phase.spec, &error)) {
            std::printf("%-24s cannot connect: %s\n", phase.name, qPrintable(error));
            continue;
        }
        waitFor(app, 1.5);  // connect, parameters, warm caches
        window.frameStats() = {};
        for (ui::PlotPanel* p : window.plots()) p->resetReplotStats();
        window.setRecordFrameStats(true);
        const Queues q0 = measureQueues(vehicle, link);
        const unsigned long msgs0 = vehicle.messages().total();
        const unsigned long updates0 = window.view3d()->sceneUpdates();
        const unsigned long frames0 = window.view3d()->framesRendered();
        const auto threads0 = cpuByThread();
        const double cpu0 = cpuSeconds();
        QElapsedTimer wall;
        wall.start();
        waitFor(app, secondsPerPhase);
        const double wallS = wall.nsecsElapsed() * 1e-9;
        const double cpu = (cpuSeconds() - cpu0) / wallS * 100;
        const auto threads1 = cpuByThread();
        window.setRecordFrameStats(false);
        const Queues q1 = measureQueues(vehicle, link);
        double replotMs = 0;
        for (ui::PlotPanel* p : window.plots()) replotMs += p->replotMsTotal();
        const auto& st = window.frameStats();
        const double frames = std::max<double>(1, double(st.refreshMs.size()));
        std::printf(
            "%-24s %8.2f %8.2f %8.2f %9.1f %9.1f %10.2f %10.1f %9.1f %9.1f %7.1f %9.0f %6.2f\n",
            phase.name, percentile(st.refreshMs, 50), percentile(st.refreshMs, 90),
            percentile(st.refreshMs, 99), percentile(st.intervalMs, 50),
            percentile(st.intervalMs, 99), replotMs / frames, replotMs / (wallS * 10),
            (window.view3d()->sceneUpdates() - updates0) / wallS,
            (window.view3d()->framesRendered() - frames0) / wallS, cpu,
            (vehicle.messages().total() - msgs0) / wallS, loadAverage());
        std::printf("    cpu %% by thread: %s\n", threadShares(threads0, threads1, wallS).c_str());
        if (phase.reportQueues) {
            printQueues("start", q0, link != nullptr);
            printQueues("end", q1, link != nullptr);
        }
        std::fflush(stdout);
    }
    window.view3d()->setVisible(true);
    std::printf(
        "draw = ms in one display refresh (GUI thread, replots excluded: they are queued); frame = "
        "ms between refreshes; replot_ms = QCustomPlot replot time per display frame, all plots; "
        "replot_%% = replots as %% of one core; 3d_upd/s = attitude changes that moved the 3D "
        "scene; 3d_fps = Qt3D frames processed and drawn (only when something changed); load = "
        "1-minute load average of the machine at the end of the phase; cpu = whole imustation "
        "process (imu-sitl not "
        "included), %% of one core\n");
    window.disconnectSource();
    sitl.stop();
    return 0;
}

}  // namespace imu::app
