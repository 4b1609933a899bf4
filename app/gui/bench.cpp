#include "bench.hpp"

#include <sys/resource.h>

#include <QApplication>
#include <QElapsedTimer>
#include <algorithm>
#include <cstdio>

#include "ui/attitude_view_3d.hpp"
#include "ui/main_window.hpp"
#include "ui/plot_panel.hpp"
#include "ui/sitl_launcher.hpp"
#include "vehicle/synthetic_source.hpp"

namespace imu::app {
namespace {

double cpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_utime.tv_sec + u.ru_utime.tv_usec * 1e-6 + u.ru_stime.tv_sec +
           u.ru_stime.tv_usec * 1e-6;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(p / 100.0 * double(v.size())))];
}

void waitFor(QApplication& app, double seconds) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < seconds * 1000) app.processEvents(QEventLoop::AllEvents, 20);
}

struct Phase {
    const char* name;
    QString spec;
    bool show3d = true;
    bool showPlots = true;
};

}  // namespace

int runBench(QApplication& app, double secondsPerPhase) {
    vehicle::Vehicle vehicle;
    const ui::SourceFactory links = ui::linkSourceFactory();
    ui::MainWindow window(
        vehicle,
        [&links](const std::string& spec, vehicle::Vehicle& v,
                 std::string& error) -> std::unique_ptr<vehicle::TelemetrySource> {
            if (spec.rfind("synthetic:", 0) == 0) {
                vehicle::SyntheticSettings s;
                s.rateHz = std::stod(spec.substr(10));
                return std::make_unique<vehicle::SyntheticSource>(v, s);
            }
            return links(spec, v, error);
        });
    window.show();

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

    std::vector<Phase> phases = {{"synthetic 100 Hz", QStringLiteral("synthetic:100")},
                                 {"synthetic 1 kHz", QStringLiteral("synthetic:1000")}};
    if (!sitlSpec.isEmpty()) {
        phases.push_back({"imu-sitl 100 Hz", sitlSpec});
        phases.push_back({"imu-sitl, 3D hidden", sitlSpec, false, true});
        phases.push_back({"imu-sitl, plots hidden", sitlSpec, true, false});
    }

    std::printf("imustation --bench: %.0f s per phase, display timer %d ms\n", secondsPerPhase,
                ui::MainWindow::kDisplayIntervalMs);
    std::printf("%-24s %8s %8s %8s %9s %9s %10s %10s %7s %9s\n", "phase", "draw_p50", "draw_p90",
                "draw_p99", "frame_p50", "frame_p99", "replot_ms", "replot_%", "cpu_%", "msgs/s");
    for (const Phase& phase : phases) {
        window.view3d()->setVisible(phase.show3d);
        for (ui::PlotPanel* p : window.plots())
            p->parentWidget()->setVisible(phase.showPlots);  // the dock
        if (!window.connectTo(phase.spec, &error)) {
            std::printf("%-24s cannot connect: %s\n", phase.name, qPrintable(error));
            continue;
        }
        waitFor(app, 1.5);  // connect, parameters, warm caches
        window.frameStats() = {};
        for (ui::PlotPanel* p : window.plots()) p->resetReplotStats();
        window.setRecordFrameStats(true);
        const unsigned long msgs0 = vehicle.messages().total();
        const double cpu0 = cpuSeconds();
        QElapsedTimer wall;
        wall.start();
        waitFor(app, secondsPerPhase);
        const double wallS = wall.nsecsElapsed() * 1e-9;
        const double cpu = (cpuSeconds() - cpu0) / wallS * 100;
        window.setRecordFrameStats(false);
        double replotMs = 0;
        unsigned long replots = 0;
        for (ui::PlotPanel* p : window.plots()) {
            replotMs += p->replotMsTotal();
            replots += p->replots();
        }
        const auto& st = window.frameStats();
        const double frames = std::max<double>(1, double(st.refreshMs.size()));
        std::printf("%-24s %8.2f %8.2f %8.2f %9.1f %9.1f %10.2f %10.1f %7.1f %9.0f\n", phase.name,
                    percentile(st.refreshMs, 50), percentile(st.refreshMs, 90),
                    percentile(st.refreshMs, 99), percentile(st.intervalMs, 50),
                    percentile(st.intervalMs, 99), replotMs / frames, replotMs / (wallS * 10), cpu,
                    (vehicle.messages().total() - msgs0) / wallS);
        (void)replots;
        std::fflush(stdout);
    }
    std::size_t stored = 0;
    for (const auto& name : vehicle.series().names()) stored += vehicle.series().size(name);
    std::printf("series store: %zu samples in %zu series (bounded ring buffers)\n", stored,
                vehicle.series().names().size());
    std::printf(
        "draw = ms in one display refresh (GUI thread, replots excluded: they are queued); frame = "
        "ms between refreshes; replot_ms = QCustomPlot replot time per display frame, all plots; "
        "replot_%% = replots as %% of one core; cpu = whole imustation process (imu-sitl not "
        "included), %% of one core\n");
    window.disconnectSource();
    sitl.stop();
    return 0;
}

}  // namespace imu::app
