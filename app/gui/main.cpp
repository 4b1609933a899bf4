// imustation [--demo] [--connect SPEC] [--bench [SECONDS]] [--screenshot FILE --quit-after S]
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <cstdio>

#include "bench.hpp"
#include "ui/main_window.hpp"
#include "ui/screenshot.hpp"
#include "vehicle/synthetic_source.hpp"

namespace {

// "synthetic[:RATE]" is served here; serial/tcp/udp wait for the link runner (core/link).
std::unique_ptr<imu::vehicle::TelemetrySource> makeSource(const std::string& spec,
                                                          imu::vehicle::Vehicle& vehicle,
                                                          std::string& error) {
    if (spec.rfind("synthetic", 0) == 0) {
        imu::vehicle::SyntheticSettings s;
        const auto colon = spec.find(':');
        if (colon != std::string::npos) {
            try {
                s.rateHz = std::stod(spec.substr(colon + 1));
            } catch (...) {
                error = "synthetic: rate '" + spec.substr(colon + 1) + "' is not a number";
                return nullptr;
            }
        }
        return std::make_unique<imu::vehicle::SyntheticSource>(vehicle, s);
    }
    error = "'" + spec + "': serial, TCP and UDP links are not wired into the GUI yet";
    return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("imustation"));
    QApplication::setApplicationName(QStringLiteral("imustation"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("IMU ground station"));
    parser.addHelpOption();
    parser.addOption(
        {QStringLiteral("demo"), QStringLiteral("Start the simulated IMU and show it.")});
    parser.addOption({QStringLiteral("connect"),
                      QStringLiteral("Connect at start: serial:DEV:BAUD|auto, tcp:HOST:PORT, "
                                     "udp:PORT, synthetic:RATE."),
                      QStringLiteral("spec")});
    parser.addOption({QStringLiteral("bench"),
                      QStringLiteral("Drive the window with 100 Hz and 1 kHz synthetic streams and "
                                     "print frame times and CPU use.")});
    parser.addOption({QStringLiteral("bench-seconds"), QStringLiteral("Seconds per bench phase."),
                      QStringLiteral("s"), QStringLiteral("8")});
    parser.addOption({QStringLiteral("screenshot"),
                      QStringLiteral("Write a PNG of the window before quitting."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("quit-after"), QStringLiteral("Quit after S seconds."),
                      QStringLiteral("s")});
    parser.process(app);

    if (parser.isSet(QStringLiteral("bench")))
        return imu::app::runBench(app, parser.value(QStringLiteral("bench-seconds")).toDouble());

    imu::vehicle::Vehicle vehicle;
    imu::ui::MainWindow window(vehicle, makeSource);
    window.show();

    QString spec = parser.value(QStringLiteral("connect"));
    if (parser.isSet(QStringLiteral("demo")) && spec.isEmpty()) {
        // imu-sitl over TCP plugs in here once the link runner is wired into the GUI; until then
        // the demo shows the synthetic IMU.
        spec = QStringLiteral("synthetic:100");
    }
    if (!spec.isEmpty()) {
        QString error;
        if (!window.connectTo(spec, &error))
            std::fprintf(stderr, "imustation: %s\n", qPrintable(error));
    }

    const QString screenshot = parser.value(QStringLiteral("screenshot"));
    if (parser.isSet(QStringLiteral("quit-after"))) {
        const int ms = int(parser.value(QStringLiteral("quit-after")).toDouble() * 1000);
        QTimer::singleShot(ms, &app, [&] {
            if (!screenshot.isEmpty()) {
                QString error;
                if (!imu::ui::saveScreenshot(&window, screenshot, &error))
                    std::fprintf(stderr, "imustation: %s\n", qPrintable(error));
                else
                    std::printf("screenshot written to %s\n", qPrintable(screenshot));
            }
            window.close();
            app.quit();
        });
    }
    return app.exec();
}
