#pragma once
// Writes what a top-level window shows, 3D view included, to an image file. QWidget::grab()
// misses native OpenGL child windows, so this grabs the window from the screen.
#include <QString>

class QWidget;

namespace imu::ui {

bool saveScreenshot(QWidget* window, const QString& path, QString* error = nullptr);

}  // namespace imu::ui
