#pragma once
// The ground station's window connected to the real firmware: imu-sitl started as a child with a
// motion profile, the window shown and connected over TCP. For the GUI tests that need a live
// stream (demo window, host EKF dock).
#include <QString>

#include "qt_app.hpp"
#include "ui/main_window.hpp"
#include "ui/sitl_launcher.hpp"

namespace imu::test {

struct SitlWindow {
    // Declared in this order: widgets need the application, the window uses the vehicle, and
    // the child goes first.
    QApplication& app = qtApp();
    vehicle::Vehicle vehicle;
    ui::MainWindow window{vehicle, ui::linkSourceFactory()};
    ui::SitlLauncher sitl;

    // Starts `program` (imu-sitl) with --motion `motion`, shows the window and connects it.
    bool start(const QString& program, const QString& motion, QString* error) {
        window.show();
        if (!sitl.start(program, {QStringLiteral("--motion"), motion}, error)) return false;
        if (!sitl.waitReady(10000)) {
            *error = QStringLiteral("imu-sitl did not come up: ") + sitl.output();
            return false;
        }
        return window.connectTo(sitl.spec(), error);
    }
};

}  // namespace imu::test
