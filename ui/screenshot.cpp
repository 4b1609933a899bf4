#include "ui/screenshot.hpp"

#include <QDir>
#include <QFileInfo>
#include <QPixmap>
#include <QScreen>
#include <QWidget>
#include <QWindow>

namespace imu::ui {

bool saveScreenshot(QWidget* window, const QString& path, QString* error) {
    QWidget* top = window->window();
    QScreen* screen = top->windowHandle() ? top->windowHandle()->screen() : top->screen();
    QPixmap pixmap = screen ? screen->grabWindow(top->winId()) : QPixmap();
    if (pixmap.isNull()) pixmap = top->grab();
    QDir().mkpath(QFileInfo(path).absolutePath());
    if (pixmap.isNull() || !pixmap.save(path)) {
        if (error) *error = QStringLiteral("could not write %1").arg(path);
        return false;
    }
    return true;
}

}  // namespace imu::ui
