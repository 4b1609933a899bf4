#pragma once
// The 3D view of the board: the only class that touches Qt3D (Qt3D is deprecated after Qt 6.8;
// replacing it with Qt Quick 3D means rewriting this class only).
#include <QWidget>

#include "math/quaternion.hpp"

namespace Qt3DCore {
class QTransform;
}
namespace Qt3DExtras {
class Qt3DWindow;
}

namespace imu::ui {

class AttitudeView3D : public QWidget {
    Q_OBJECT
  public:
    explicit AttitudeView3D(QWidget* parent = nullptr);

    // Body FRD to earth NED, as everywhere in the project.
    void setAttitude(const quat::Quat<double>& qNed);
    void resetCamera();

  private:
    Qt3DExtras::Qt3DWindow* window_ = nullptr;
    Qt3DCore::QTransform* boardTransform_ = nullptr;
};

}  // namespace imu::ui
