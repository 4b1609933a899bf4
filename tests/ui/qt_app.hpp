#pragma once
// One QApplication for the whole test executable (gtest_main owns main()).
#include <QApplication>
#include <QStandardPaths>

#include "ui/attitude_view_3d.hpp"

inline QApplication& qtApp() {
    static int argc = 1;
    static char name[] = "test_ui";
    static char* argv[] = {name, nullptr};
    static QApplication* app = [] {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM",
                    qEnvironmentVariableIsEmpty("DISPLAY") ? "offscreen" : "xcb");
        imu::ui::selectQt3dRenderer();  // before any thread starts (it writes the environment)
        QStandardPaths::setTestModeEnabled(true);  // QSettings away from the user's
        auto* a = new QApplication(argc, argv);
        QApplication::setOrganizationName(QStringLiteral("imustation-test"));
        QApplication::setApplicationName(QStringLiteral("imustation-test"));
        return a;
    }();
    return *app;
}
