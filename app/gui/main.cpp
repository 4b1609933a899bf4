// imustation [--demo [--demo-motion NAME] [--demo-target sitl|qemu]] [--connect SPEC]
//            [--forward udp:HOST:PORT]... [--bench]
//            [--screenshot FILE --quit-after S]
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTimer>
#include <cstdio>

#include "bench.hpp"
#include "ui/attitude_view_3d.hpp"
#include "ui/main_window.hpp"
#include "ui/screenshot.hpp"
#include "ui/sitl_launcher.hpp"
#include "ui/termination_signals.hpp"

namespace {
void addOptions(QCommandLineParser& parser) {
    parser.setApplicationDescription(QStringLiteral("IMU ground station"));
    parser.addHelpOption();
    parser.addOption({QStringLiteral("demo"),
                      QStringLiteral("Start the simulated IMU firmware (imu-sitl, next to this "
                                     "program) and connect to it over TCP.")});
    parser.addOption({QStringLiteral("demo-motion"),
                      QStringLiteral("Motion of the demo board: static, ratetable, tumble, drive, "
                                     "oneaxis."),
                      QStringLiteral("name"), QStringLiteral("tumble")});
    parser.addOption(
        {QStringLiteral("demo-target"),
         QStringLiteral("What --demo runs: sitl (imu-sitl on the PC) or qemu (the "
                        "Cortex-M3 image on QEMU; motions static, ratetable, tumble)."),
         QStringLiteral("target"), QStringLiteral("sitl")});
    parser.addOption({QStringLiteral("connect"),
                      QStringLiteral("Connect at start: serial:DEV:BAUD|auto, tcp:HOST:PORT, "
                                     "udp:PORT, or replay:FILE.tlog to play a log back."),
                      QStringLiteral("spec")});
    parser.addOption(
        {QStringLiteral("forward"),
         QStringLiteral("Share the link: send every MAVLink frame from the IMU to "
                        "udp:HOST:PORT, and what comes back to the IMU (QGroundControl, "
                        "MAVProxy...). Repeatable; overrides the link settings' list "
                        "for this run."),
         QStringLiteral("udp:HOST:PORT")});
    parser.addOption({QStringLiteral("bench"),
                      QStringLiteral("Drive the window with 100 Hz and 1 kHz synthetic streams and "
                                     "imu-sitl, print frame times and CPU use.")});
    parser.addOption({QStringLiteral("bench-seconds"), QStringLiteral("Seconds per bench phase."),
                      QStringLiteral("s"), QStringLiteral("8")});
    parser.addOption({QStringLiteral("screenshot"),
                      QStringLiteral("Write a PNG of the window before quitting."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("quit-after"), QStringLiteral("Quit after S seconds."),
                      QStringLiteral("s")});
}

// --help must work without a display, so it is answered before QApplication opens one.
bool wantsHelp(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const QByteArray a(argv[i]);
        if (a == "--help" || a == "-h" || a == "--help-all" || a == "-?") return true;
    }
    return false;
}
}  // namespace

int main(int argc, char** argv) {
    if (wantsHelp(argc, argv)) {
        QCoreApplication core(argc, argv);
        QCoreApplication::setApplicationName(QStringLiteral("imustation"));
        QCommandLineParser parser;
        addOptions(parser);
        parser.process(core);  // prints the help and exits
        return 0;
    }
    imu::ui::selectQt3dRenderer();  // before any thread starts
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("imustation"));
    QApplication::setApplicationName(QStringLiteral("imustation"));
    // The installed desktop entry and hicolor icon (resources/desktop, resources/icons).
    QGuiApplication::setDesktopFileName(QStringLiteral("imustation"));
    QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("imustation")));

    QCommandLineParser parser;
    addOptions(parser);
    parser.process(app);

    if (parser.isSet(QStringLiteral("bench")))
        return imu::app::runBench(app, parser.value(QStringLiteral("bench-seconds")).toDouble());

    imu::vehicle::Vehicle vehicle;
    imu::ui::MainWindow window(vehicle, imu::ui::linkSourceFactory());
    window.show();
    if (parser.isSet(QStringLiteral("forward"))) {
        QString error;
        if (!window.setForwardTargets(parser.values(QStringLiteral("forward")), false, &error)) {
            std::fprintf(stderr, "imustation: --forward %s\n", qPrintable(error));
            return 2;
        }
    }

    // A kill, Ctrl+C or a logout ends the window as closing it does (the recording complete);
    // the exit status is the shell's 128 + signal number.
    int endedBySignal = 0;
    imu::ui::TerminationSignals termination;
    QObject::connect(&termination, &imu::ui::TerminationSignals::received, &app, [&](int sig) {
        if (endedBySignal) return;
        endedBySignal = sig;
        std::fprintf(stderr, "imustation: signal %d, closing\n", sig);
        window.close();
        app.exit(128 + sig);
    });

    // Declared after the window: destroyed (and the child terminated) before it.
    imu::ui::SitlLauncher sitl;
    QString spec = parser.value(QStringLiteral("connect"));
    if (parser.isSet(QStringLiteral("demo")) && spec.isEmpty()) {
        QString error;
        const bool qemu = parser.value(QStringLiteral("demo-target")) == QStringLiteral("qemu");
        QStringList args{QStringLiteral("--motion"), parser.value(QStringLiteral("demo-motion"))};
        QString program;
#ifdef IMU_FIRMWARE_QEMU_SCRIPT
        if (qemu) {
            program = QStringLiteral(IMU_FIRMWARE_QEMU_SCRIPT);
            args += {QStringLiteral("--wait"), QStringLiteral("--elf"),
                     QStringLiteral(IMU_FIRMWARE_QEMU_ELF)};
        }
#else
        if (qemu) error = QStringLiteral("built without the MCU images (arm-none-eabi toolchain)");
#endif
        if (!qemu) program = imu::ui::SitlLauncher::locate(&error);
        if (program.isEmpty() || !sitl.start(program, args, &error)) {
            std::fprintf(stderr, "imustation --demo: %s\n", qPrintable(error));
            return 1;
        }
        if (!sitl.waitReady(10000)) {
            if (endedBySignal) return 128 + endedBySignal;
            std::fprintf(stderr, "imustation --demo: %s did not report its TCP port: %s\n",
                         qemu ? "firmware-qemu" : "imu-sitl", qPrintable(sitl.output()));
            return 1;
        }
        spec = sitl.spec();
        std::printf("imustation --demo: %s (pid %lld) on %s\n", qemu ? "firmware-qemu" : "imu-sitl",
                    static_cast<long long>(sitl.processId()), qPrintable(spec));
        std::fflush(stdout);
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
    const int code = endedBySignal ? 128 + endedBySignal : app.exec();
    window.disconnectSource();
    sitl.stop();
    return endedBySignal ? 128 + endedBySignal : code;
}
