#include "bench.hpp"

#include <sys/resource.h>

#include <QApplication>
#include <QElapsedTimer>
#include <algorithm>
#include <cstdio>

#include "ui/main_window.hpp"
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

}  // namespace

int runBench(QApplication& app, double secondsPerPhase) {
    vehicle::Vehicle vehicle;
    int rateHz = 100;
    ui::MainWindow window(vehicle,
                          [&rateHz](const std::string&, vehicle::Vehicle& v, std::string&) {
                              vehicle::SyntheticSettings s;
                              s.rateHz = rateHz;
                              return std::make_unique<vehicle::SyntheticSource>(v, s);
                          });
    window.show();
    std::printf("imustation --bench: %.0f s per phase, display timer %d ms\n", secondsPerPhase,
                ui::MainWindow::kDisplayIntervalMs);
    std::printf("%8s %9s %9s %9s %9s %10s %10s %8s %10s\n", "rate_Hz", "draw_p50", "draw_p90",
                "draw_p99", "draw_max", "frame_p50", "frame_p99", "cpu_%", "msgs");
    for (int rate : {100, 1000}) {
        rateHz = rate;
        window.connectTo(QStringLiteral("synthetic:%1").arg(rate));
        waitFor(app, 1.0);  // warm up
        window.frameStats() = {};
        window.setRecordFrameStats(true);
        const double cpu0 = cpuSeconds();
        QElapsedTimer wall;
        wall.start();
        waitFor(app, secondsPerPhase);
        const double cpu = (cpuSeconds() - cpu0) / (wall.nsecsElapsed() * 1e-9) * 100;
        window.setRecordFrameStats(false);
        const auto& st = window.frameStats();
        std::printf("%8d %9.2f %9.2f %9.2f %9.2f %10.1f %10.1f %8.1f %10lu\n", rate,
                    percentile(st.refreshMs, 50), percentile(st.refreshMs, 90),
                    percentile(st.refreshMs, 99), percentile(st.refreshMs, 100),
                    percentile(st.intervalMs, 50), percentile(st.intervalMs, 99), cpu,
                    vehicle.messages().total());
        std::size_t stored = 0;
        for (const auto& name : vehicle.series().names()) stored += vehicle.series().size(name);
        std::printf("         series store: %zu samples in %zu series (bounded ring buffers)\n",
                    stored, vehicle.series().names().size());
    }
    std::printf(
        "draw = ms spent in one display refresh (GUI thread); frame = ms between refreshes; "
        "cpu = whole process, %% of one core\n");
    window.disconnectSource();
    return 0;
}

}  // namespace imu::app
