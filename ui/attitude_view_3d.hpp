#pragma once
// The 3D view of the board: the only class that touches Qt3D (Qt3D is deprecated after Qt 6.8;
// replacing it with Qt Quick 3D means rewriting this class only).
//
// The scene renders on demand: a frame is drawn only when the board (or the reference board)
// turned by more than kMinTurnRad since the last drawn attitude, or the camera moved.
#include <QWidget>

#include "math/quaternion.hpp"

namespace Qt3DCore {
class QEntity;
class QTransform;
}  // namespace Qt3DCore
namespace Qt3DExtras {
class Qt3DWindow;
}

namespace imu::ui {

class AttitudeView3D : public QWidget {
    Q_OBJECT
  public:
    // Smaller turns than this (0.05 deg) are not worth a frame.
    static constexpr double kMinTurnRad = 0.05 * 3.14159265358979323846 / 180.0;

    explicit AttitudeView3D(QWidget* parent = nullptr);

    // Body FRD to earth NED, as everywhere in the project.
    void setAttitude(const quat::Quat<double>& qNed);
    // A second, translucent board for a reference attitude (e.g. the host EKF); hidden by default.
    void setReferenceAttitude(const quat::Quat<double>& qNed);
    void setReferenceVisible(bool visible);
    bool referenceVisible() const { return referenceVisible_; }
    void resetCamera();

    // How many attitude updates changed the scene (the rest were below kMinTurnRad), for the bench.
    unsigned long sceneUpdates() const { return sceneUpdates_; }
    // The OpenGL renderer string (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"), once the view has
    // rendered; empty before.
    QString glRenderer() const;

  private:
    // Moves `t` to qNed when it turned by more than kMinTurnRad from `drawn`.
    bool updateTransform(Qt3DCore::QTransform* t, quat::Quat<double>& drawn,
                         const quat::Quat<double>& qNed);

    Qt3DExtras::Qt3DWindow* window_ = nullptr;
    Qt3DCore::QTransform* boardTransform_ = nullptr;
    Qt3DCore::QEntity* reference_ = nullptr;
    Qt3DCore::QTransform* referenceTransform_ = nullptr;
    quat::Quat<double> drawn_ = quat::identity<double>();
    quat::Quat<double> referenceDrawn_ = quat::identity<double>();
    bool referenceVisible_ = false;
    bool referencePending_ = false;  // referenceDrawn_ not yet applied (set while hidden)
    unsigned long sceneUpdates_ = 0;
};

}  // namespace imu::ui
