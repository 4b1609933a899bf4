#pragma once
// The 3D view of the board: the only class that touches Qt3D (Qt3D is deprecated after Qt 6.8;
// replacing it with Qt Quick 3D means rewriting this class only).
//
// The view drives Qt3D's frame loop itself (QAspectEngine in Manual run mode): a frame is
// processed and drawn only when something changed, i.e. the board (or the reference board) turned
// by more than kMinTurnRad since the last drawn attitude, the reference was shown or hidden, the
// window was resized or exposed, or the user handled the camera (frames then keep coming at
// kInputFrameIntervalMs for kInputLingerMs so the orbit controller animates). With nothing to draw
// the view costs nothing: Qt3D's own loop would tick its aspect jobs 60 times a second forever.
#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include "math/quaternion.hpp"
#include "math/units.hpp"
#include "ui/attitude_freshness.hpp"

class QLabel;
class QWindow;
namespace Qt3DCore {
class QAspectEngine;
class QComponent;
class QEntity;
class QTransform;
}  // namespace Qt3DCore
namespace Qt3DRender {
class QCamera;
class QRenderSettings;
}  // namespace Qt3DRender

namespace imu::ui {

// Picks Qt3D's OpenGL renderer (QT3D_RENDERER, unless the user set one) and sets QSG_RHI_BACKEND,
// which Qt3DExtras::setupWindowSurface writes in every view. Call it before any thread starts: a
// new variable reallocates the environment, and a thread reading it then can crash (it did:
// libserialport's port listing, on the port watcher's thread, read the freed array).
void selectQt3dRenderer();

class AttitudeView3D : public QWidget {
    Q_OBJECT
  public:
    // Smaller turns than this (0.05 deg) are not worth a frame.
    static constexpr double kMinTurnRad = units::degToRad(0.05);
    // Frame pacing while the scene changes or the user moves the camera (about 60 Hz).
    static constexpr int kInputFrameIntervalMs = 16;
    // After the last mouse, wheel or key event, frames keep coming this long.
    static constexpr int kInputLingerMs = 500;

    explicit AttitudeView3D(QWidget* parent = nullptr);
    ~AttitudeView3D() override;

    // Body FRD to earth NED, as everywhere in the project. The board shows from the first one.
    void setAttitude(const quat::Quat<double>& qNed);
    // No attitude yet: no board, a banner says so. Stale: the board grey, the banner says since
    // when. Live: the board in colour, no banner.
    void setStatus(const AttitudeStatus& status);
    const AttitudeStatus& status() const { return status_; }
    QString bannerText() const;
    // A second, translucent board for a reference attitude (e.g. the host EKF); hidden by default.
    void setReferenceAttitude(const quat::Quat<double>& qNed);
    void setReferenceVisible(bool visible);
    bool referenceVisible() const { return referenceVisible_; }
    void resetCamera();

    // How many attitude updates changed the scene (the rest were below kMinTurnRad), for the bench.
    unsigned long sceneUpdates() const { return sceneUpdates_; }
    // Qt3D frames processed (and drawn) so far: zero growth while nothing changes.
    unsigned long framesRendered() const { return framesRendered_; }
    // True while a frame is due (a change not drawn yet, or the camera animation after input).
    bool framePending() const { return frameTimer_.isActive(); }
    // Expose, show and resize events seen from the window system: each one asks for a frame,
    // whether or not the scene changed (a late Expose on a loaded X server does).
    unsigned long windowSystemRedraws() const { return windowSystemRedraws_; }
    // The OpenGL renderer string (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"), once the view has
    // rendered; empty before.
    QString glRenderer() const;

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    // Moves `t` to qNed when it turned by more than kMinTurnRad from `drawn`.
    bool updateTransform(Qt3DCore::QTransform* t, quat::Quat<double>& drawn,
                         const quat::Quat<double>& qNed);
    // Asks for `frames` more frames (a change may need a second one to settle).
    void requestFrames(int frames);
    void startEngine();
    void renderFrame();

    QWindow* window_ = nullptr;
    Qt3DCore::QAspectEngine* engine_ = nullptr;
    Qt3DCore::QEntity* root_ = nullptr;  // owned by engine_ once started
    Qt3DRender::QCamera* camera_ = nullptr;
    Qt3DRender::QRenderSettings* renderSettings_ = nullptr;
    Qt3DCore::QTransform* boardTransform_ = nullptr;
    Qt3DCore::QEntity* board_ = nullptr;
    Qt3DCore::QComponent* boardMaterial_ = nullptr;
    Qt3DCore::QComponent* staleMaterial_ = nullptr;
    QLabel* banner_ = nullptr;
    AttitudeStatus status_{AttitudeFreshness::None, tr("no attitude yet")};
    Qt3DCore::QEntity* reference_ = nullptr;
    Qt3DCore::QTransform* referenceTransform_ = nullptr;
    quat::Quat<double> drawn_ = quat::identity<double>();
    quat::Quat<double> referenceDrawn_ = quat::identity<double>();
    bool referenceVisible_ = false;
    bool referencePending_ = false;  // referenceDrawn_ not yet applied (set while hidden)
    bool started_ = false;           // root entity given to the engine
    QTimer frameTimer_;
    QElapsedTimer sinceInput_;  // invalid: no input yet
    QElapsedTimer sinceFrame_;  // invalid: no frame yet
    int framesDue_ = 0;
    unsigned long sceneUpdates_ = 0;
    unsigned long framesRendered_ = 0;
    unsigned long windowSystemRedraws_ = 0;
};

}  // namespace imu::ui
