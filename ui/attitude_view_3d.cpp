#include "ui/attitude_view_3d.hpp"

#include <QMatrix3x3>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QQuaternion>
#include <QResizeEvent>
#include <QVBoxLayout>
#include <QWindow>
#include <Qt3DCore/QAspectEngine>
#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QCoreAspect>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QConeMesh>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DExtras/QCylinderMesh>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <Qt3DExtras/QExtrudedTextMesh>
#include <Qt3DExtras/QForwardRenderer>
#include <Qt3DExtras/QOrbitCameraController>
#include <Qt3DExtras/QPhongMaterial>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DInput/QInputAspect>
#include <Qt3DInput/QInputSettings>
#include <Qt3DLogic/QLogicAspect>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QRenderAspect>
#include <Qt3DRender/QRenderCapabilities>
#include <Qt3DRender/QRenderSettings>
#include <cmath>

#include "math/quaternion.hpp"

namespace imu::ui {
namespace {

// The one place where NED meets the scene. Qt3D's scene is Y-up and right-handed; we put
// x = east, y = up, z = south (north is -z, into the screen):
//   scene = kSceneFromNed * ned.
// The board's geometry is built in body FRD coordinates, so its transform is
// kSceneFromNed * R(q) (body to NED, then NED to scene).
const quat::Mat3<double> kSceneFromNed = (quat::Mat3<double>() << 0, 1, 0,  // x = east
                                          0, 0, -1,                         // y = -down
                                          -1, 0, 0)                         // z = -north
                                             .finished();

QQuaternion toQQuaternion(const quat::Mat3<double>& m) {
    QMatrix3x3 qm;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) qm(r, c) = float(m(r, c));
    return QQuaternion::fromRotationMatrix(qm);
}

// The GL renderer of this machine, asked once with a throw-away context (Qt3D's own capabilities
// are only known after its first frame, too late to choose the surface format).
QString probeGlRenderer() {
    static const QString renderer = [] {
        QOpenGLContext context;
        if (!context.create()) return QString();
        QOffscreenSurface surface;
        surface.setFormat(context.format());
        surface.create();
        if (!context.makeCurrent(&surface)) return QString();
        const auto* s =
            reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER));
        QString name = s ? QString::fromLatin1(s) : QString();
        context.doneCurrent();
        return name;
    }();
    return renderer;
}

bool isSoftwareGl(const QString& renderer) {
    return renderer.contains(QLatin1String("llvmpipe"), Qt::CaseInsensitive) ||
           renderer.contains(QLatin1String("softpipe"), Qt::CaseInsensitive) ||
           renderer.contains(QLatin1String("swrast"), Qt::CaseInsensitive);
}

// Boxes and arrows get their look from a Style: opaque Phong, or the reference board's one shared
// translucent material.
struct Style {
    Qt3DRender::QMaterial* shared = nullptr;  // when set, every part uses it

    Qt3DRender::QMaterial* material(QColor color, float shininess, int darker) const {
        if (shared) return shared;
        auto* m = new Qt3DExtras::QPhongMaterial();
        m->setDiffuse(color);
        m->setAmbient(color.darker(darker));
        m->setShininess(shininess);
        return m;
    }
};

// Positions in the helper below are in the parent's coordinates.
Qt3DCore::QEntity* addBox(Qt3DCore::QEntity* parent, QVector3D size, QVector3D at, QColor color,
                          const Style& style, float shininess = 20) {
    auto* e = new Qt3DCore::QEntity(parent);
    auto* mesh = new Qt3DExtras::QCuboidMesh();
    mesh->setXExtent(size.x());
    mesh->setYExtent(size.y());
    mesh->setZExtent(size.z());
    auto* t = new Qt3DCore::QTransform();
    t->setTranslation(at);
    e->addComponent(mesh);
    e->addComponent(style.material(color, shininess, 250));
    e->addComponent(t);
    return e;
}

// An arrow along +axis (unit vector in the parent's coordinates) from the origin.
void addArrow(Qt3DCore::QEntity* parent, QVector3D axis, float length, QColor color,
              const Style& style) {
    Qt3DRender::QMaterial* material = style.material(color, 20, 200);
    // Qt3D cylinders and cones run along their local +y.
    const QQuaternion along = QQuaternion::rotationTo(QVector3D(0, 1, 0), axis);
    auto* shaft = new Qt3DCore::QEntity(parent);
    auto* shaftMesh = new Qt3DExtras::QCylinderMesh();
    shaftMesh->setRadius(0.025f);
    shaftMesh->setLength(length);
    auto* shaftT = new Qt3DCore::QTransform();
    shaftT->setRotation(along);
    shaftT->setTranslation(axis * (length / 2));
    shaft->addComponent(shaftMesh);
    shaft->addComponent(material);
    shaft->addComponent(shaftT);
    auto* tip = new Qt3DCore::QEntity(parent);
    auto* tipMesh = new Qt3DExtras::QConeMesh();
    tipMesh->setBottomRadius(0.07f);
    tipMesh->setLength(0.2f);
    auto* tipT = new Qt3DCore::QTransform();
    tipT->setRotation(along);
    tipT->setTranslation(axis * (length + 0.1f));
    tip->addComponent(tipMesh);
    tip->addComponent(material);
    tip->addComponent(tipT);
}

// The GY-85 board in body FRD coordinates: x forward, y right, z down (so "up" is -z).
void buildBoard(Qt3DCore::QEntity* board) {
    const Style opaque;
    const float thickness = 0.06f;
    addBox(board, {2.2f, 1.5f, thickness}, {0, 0, 0}, QColor(20, 120, 45), opaque, 5);
    const float top = -thickness / 2;
    // Chips: gyro (ITG-3205), accelerometer (ADXL345), magnetometer (HMC5883L), regulator.
    addBox(board, {0.32f, 0.32f, 0.08f}, {0.45f, -0.35f, top - 0.04f}, QColor(25, 25, 28), opaque);
    addBox(board, {0.28f, 0.22f, 0.06f}, {0.45f, 0.35f, top - 0.03f}, QColor(35, 35, 40), opaque);
    addBox(board, {0.26f, 0.26f, 0.06f}, {-0.15f, 0.0f, top - 0.03f}, QColor(30, 30, 34), opaque);
    addBox(board, {0.2f, 0.12f, 0.07f}, {-0.35f, 0.5f, top - 0.035f}, QColor(50, 50, 55), opaque);
    // A row of gold pads and a black pin header along the back edge.
    addBox(board, {0.12f, 1.3f, 0.14f}, {-0.98f, 0, top - 0.07f}, QColor(15, 15, 15), opaque);
    for (int i = 0; i < 8; ++i) {
        const float y = -0.56f + i * 0.16f;
        addBox(board, {0.03f, 0.03f, 0.32f}, {-0.98f, y, top - 0.16f}, QColor(212, 175, 55), opaque,
               80);
    }
    // A white silk-screen arrow near the front edge marks the forward direction.
    addBox(board, {0.35f, 0.04f, 0.005f}, {0.85f, 0, top - 0.003f}, QColor(235, 235, 235), opaque);
    // Body axes: X red forward, Y green right, Z blue down.
    addArrow(board, {1, 0, 0}, 1.6f, QColor(220, 40, 40), opaque);
    addArrow(board, {0, 1, 0}, 1.3f, QColor(40, 200, 60), opaque);
    addArrow(board, {0, 0, 1}, 1.0f, QColor(50, 90, 230), opaque);
}

// The reference board: the same outline and a forward arrow, in one translucent colour.
void buildReferenceBoard(Qt3DCore::QEntity* board) {
    auto* material = new Qt3DExtras::QDiffuseSpecularMaterial(board);
    material->setAlphaBlendingEnabled(true);
    material->setDiffuse(QColor(255, 140, 230, 90));  // translucent magenta
    material->setAmbient(QColor(120, 50, 110));
    material->setSpecular(QColor(40, 40, 40));
    material->setShininess(10);
    const Style translucent{material};
    addBox(board, {2.24f, 1.54f, 0.08f}, {0, 0, 0}, {}, translucent);
    addArrow(board, {1, 0, 0}, 1.6f, {}, translucent);
}

// Thin flat strips lying in the plane y = const, merged into one mesh: the whole ground grid is
// one draw call (a box per line cost 42).
Qt3DCore::QEntity* addStrips(Qt3DCore::QEntity* parent, const std::vector<QRectF>& strips, float y,
                             QColor color) {
    QByteArray bytes;
    bytes.resize(qsizetype(strips.size() * 6 * 6 * sizeof(float)));
    float* v = reinterpret_cast<float*>(bytes.data());
    for (const QRectF& r : strips) {
        const float x0 = float(r.left()), x1 = float(r.right());
        const float z0 = float(r.top()), z1 = float(r.bottom());
        for (const auto& [x, z] :
             {std::pair{x0, z0}, {x0, z1}, {x1, z1}, {x0, z0}, {x1, z1}, {x1, z0}}) {
            *v++ = x, *v++ = y, *v++ = z;  // position
            *v++ = 0, *v++ = 1, *v++ = 0;  // normal, up
        }
    }
    auto* geometry = new Qt3DCore::QGeometry();
    auto* buffer = new Qt3DCore::QBuffer(geometry);
    buffer->setData(bytes);
    const auto attribute = [&](const QString& name, uint offset) {
        auto* a = new Qt3DCore::QAttribute(geometry);
        a->setName(name);
        a->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
        a->setVertexBaseType(Qt3DCore::QAttribute::Float);
        a->setVertexSize(3);
        a->setBuffer(buffer);
        a->setByteStride(6 * sizeof(float));
        a->setByteOffset(offset);
        a->setCount(uint(strips.size() * 6));
        geometry->addAttribute(a);
    };
    attribute(Qt3DCore::QAttribute::defaultPositionAttributeName(), 0);
    attribute(Qt3DCore::QAttribute::defaultNormalAttributeName(), 3 * sizeof(float));
    auto* renderer = new Qt3DRender::QGeometryRenderer();
    renderer->setGeometry(geometry);
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    auto* e = new Qt3DCore::QEntity(parent);
    e->addComponent(renderer);
    e->addComponent(Style{}.material(color, 5, 250));
    return e;
}

// Ground grid and north marker, in scene coordinates (y up, north -z).
void buildGround(Qt3DCore::QEntity* root) {
    const float y = -1.3f, half = 5.0f, step = 0.5f;
    std::vector<QRectF> minor, axes;
    for (float v = -half; v <= half + 1e-3f; v += step) {
        const bool axis = std::abs(v) < 1e-3f;
        const float w = axis ? 0.025f : 0.01f;
        auto& into = axis ? axes : minor;
        into.push_back(QRectF(-half, v - w / 2, 2 * half, w));  // along x
        into.push_back(QRectF(v - w / 2, -half, w, 2 * half));  // along z
    }
    addStrips(root, minor, y, QColor(150, 160, 175));
    addStrips(root, axes, y + 0.001f, QColor(200, 205, 215));
    addArrow(root, {0, 0, -1}, half - 0.6f, QColor(240, 170, 30), Style{});
    auto* text = new Qt3DCore::QEntity(root);
    auto* mesh = new Qt3DExtras::QExtrudedTextMesh();
    mesh->setText(QStringLiteral("N"));
    mesh->setDepth(0.05f);
    auto* material = new Qt3DExtras::QPhongMaterial();
    material->setDiffuse(QColor(240, 170, 30));
    auto* t = new Qt3DCore::QTransform();
    t->setScale(0.9f);
    t->setRotationX(-90);
    t->setTranslation({-0.3f, y + 0.01f, -half - 0.4f});
    text->addComponent(mesh);
    text->addComponent(material);
    text->addComponent(t);
}

QQuaternion sceneRotation(const quat::Quat<double>& qNed) {
    return toQQuaternion(kSceneFromNed * quat::toRotationMatrix(quat::normalized(qNed)));
}

bool isInput(QEvent::Type type) {
    switch (type) {
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonRelease:
        case QEvent::MouseButtonDblClick:
        case QEvent::MouseMove:
        case QEvent::Wheel:
        case QEvent::KeyPress:
        case QEvent::KeyRelease:
        case QEvent::TouchBegin:
        case QEvent::TouchUpdate:
        case QEvent::TouchEnd:
            return true;
        default:
            return false;
    }
}

}  // namespace

AttitudeView3D::AttitudeView3D(QWidget* parent) : QWidget(parent) {
    // What Qt3DExtras::Qt3DWindow sets up, except that the frame loop is ours (Manual run mode):
    // under Xvfb or without vsync, Qt3D's own loop runs its aspect jobs at 60 Hz even with
    // nothing to draw. The render aspect submits right after the jobs of each processFrame().
    window_ = new QWindow();
    Qt3DExtras::setupWindowSurface(window_, Qt3DRender::API::RHI);
    // setupWindowSurface asks for 4x MSAA; on a software rasteriser that multiplies the fill cost.
    if (isSoftwareGl(probeGlRenderer())) {
        QSurfaceFormat format = window_->format();
        format.setSamples(0);
        window_->setFormat(format);
    }
    engine_ = new Qt3DCore::QAspectEngine(this);
    engine_->registerAspect(new Qt3DCore::QCoreAspect());
    engine_->registerAspect(new Qt3DRender::QRenderAspect(Qt3DRender::QRenderAspect::Automatic));
    engine_->registerAspect(new Qt3DInput::QInputAspect());
    engine_->registerAspect(new Qt3DLogic::QLogicAspect());  // frame actions: the orbit controller
    engine_->setRunMode(Qt3DCore::QAspectEngine::Manual);

    root_ = new Qt3DCore::QEntity();
    camera_ = new Qt3DRender::QCamera(root_);
    auto* frameGraph = new Qt3DExtras::QForwardRenderer();
    frameGraph->setCamera(camera_);
    frameGraph->setSurface(window_);
    frameGraph->setClearColor(QColor(38, 46, 60));
    renderSettings_ = new Qt3DRender::QRenderSettings();
    renderSettings_->setActiveFrameGraph(frameGraph);
    // Every processFrame() is one we asked for because something changed: draw it.
    renderSettings_->setRenderPolicy(Qt3DRender::QRenderSettings::Always);
    auto* inputSettings = new Qt3DInput::QInputSettings();
    inputSettings->setEventSource(window_);
    root_->addComponent(renderSettings_);
    root_->addComponent(inputSettings);

    const auto addLight = [this](QVector3D direction, float intensity) {
        auto* e = new Qt3DCore::QEntity(root_);
        auto* light = new Qt3DRender::QDirectionalLight();
        light->setWorldDirection(direction);
        light->setIntensity(intensity);
        e->addComponent(light);
    };
    addLight({-0.4f, -1.0f, -0.5f}, 1.0f);
    addLight({0.6f, 0.3f, 0.8f}, 0.45f);

    auto* board = new Qt3DCore::QEntity(root_);
    boardTransform_ = new Qt3DCore::QTransform();
    board->addComponent(boardTransform_);
    buildBoard(board);
    buildGround(root_);
    // Last in the tree: translucent parts are drawn after the opaque ones they let show through.
    reference_ = new Qt3DCore::QEntity(root_);
    referenceTransform_ = new Qt3DCore::QTransform();
    reference_->addComponent(referenceTransform_);
    buildReferenceBoard(reference_);
    reference_->setEnabled(false);
    boardTransform_->setRotation(sceneRotation(drawn_));
    referenceTransform_->setRotation(sceneRotation(referenceDrawn_));

    camera_->lens()->setPerspectiveProjection(40.0f, 16.0f / 9.0f, 0.1f, 100.0f);
    resetCamera();
    auto* controller = new Qt3DExtras::QOrbitCameraController(root_);
    controller->setCamera(camera_);
    controller->setLinearSpeed(8.0f);
    controller->setLookSpeed(180.0f);

    frameTimer_.setInterval(kInputFrameIntervalMs);
    frameTimer_.setTimerType(Qt::PreciseTimer);
    connect(&frameTimer_, &QTimer::timeout, this, &AttitudeView3D::renderFrame);
    window_->installEventFilter(this);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    QWidget* container = QWidget::createWindowContainer(window_, this);
    container->setMinimumSize(200, 150);
    container->setFocusPolicy(Qt::StrongFocus);
    layout->addWidget(container);
}

AttitudeView3D::~AttitudeView3D() {
    frameTimer_.stop();
    window_->removeEventFilter(this);
    // The engine goes first, while the window it draws into still exists.
    delete engine_;
    engine_ = nullptr;
    if (!started_) delete root_;
}

void AttitudeView3D::startEngine() {
    if (started_) return;
    started_ = true;
    engine_->setRootEntity(Qt3DCore::QEntityPtr(root_));
}

void AttitudeView3D::requestFrames(int frames) {
    framesDue_ = std::max(framesDue_, frames);
    if (!frameTimer_.isActive()) frameTimer_.start();
}

void AttitudeView3D::renderFrame() {
    if (!started_ || !window_->isExposed()) {
        frameTimer_.stop();  // the next Expose asks again; framesDue_ is kept
        return;
    }
    engine_->processFrame();
    ++framesRendered_;
    sinceFrame_.start();
    // Qt3D's input handler filters the window's events once its first frame ran; ours goes in
    // front of it again so that a first input after a pause can be preceded by a frame.
    if (framesRendered_ == 1) window_->installEventFilter(this);
    if (framesDue_ > 0) --framesDue_;
    const bool animating = sinceInput_.isValid() && sinceInput_.elapsed() < kInputLingerMs;
    if (framesDue_ == 0 && !animating) frameTimer_.stop();
}

bool AttitudeView3D::eventFilter(QObject* watched, QEvent* event) {
    if (watched != window_) return QWidget::eventFilter(watched, event);
    const QEvent::Type type = event->type();
    if (type == QEvent::Show || type == QEvent::Expose) {
        startEngine();
        // A first frame loads buffers and shaders; the second one has everything in place.
        if (window_->isExposed()) requestFrames(started_ && framesRendered_ == 0 ? 3 : 1);
    } else if (type == QEvent::Resize) {
        const QSize size = static_cast<QResizeEvent*>(event)->size();
        camera_->setAspectRatio(float(size.width()) / float(std::max(1, size.height())));
        requestFrames(1);
    } else if (isInput(type)) {
        // The camera controller moves by speed x frame time: after a pause, the frame time of
        // the first frame would be the whole pause. A frame now, before Qt3D sees this event,
        // makes the next one short.
        if (!frameTimer_.isActive() && framesRendered_ > 0 &&
            (!sinceFrame_.isValid() || sinceFrame_.elapsed() > 2 * kInputFrameIntervalMs) &&
            window_->isExposed()) {
            engine_->processFrame();
            ++framesRendered_;
            sinceFrame_.start();
        }
        sinceInput_.start();
        requestFrames(1);
    }
    return false;
}

void AttitudeView3D::resetCamera() {
    // From south-east and above, looking north at the board.
    camera_->setPosition(QVector3D(2.8f, 2.6f, 4.6f));
    camera_->setUpVector(QVector3D(0, 1, 0));
    camera_->setViewCenter(QVector3D(0, -0.2f, 0));
    requestFrames(1);
}

bool AttitudeView3D::updateTransform(Qt3DCore::QTransform* t, quat::Quat<double>& drawn,
                                     const quat::Quat<double>& qNed) {
    if (!qNed.allFinite() || quat::angleBetween(drawn, qNed) < kMinTurnRad) return false;
    drawn = quat::normalized(qNed);
    t->setRotation(sceneRotation(drawn));
    ++sceneUpdates_;
    requestFrames(1);
    return true;
}

void AttitudeView3D::setAttitude(const quat::Quat<double>& qNed) {
    updateTransform(boardTransform_, drawn_, qNed);
}

void AttitudeView3D::setReferenceAttitude(const quat::Quat<double>& qNed) {
    // Hidden, it still follows (cheaply: no frame is drawn for a disabled entity's move).
    if (referenceVisible_)
        updateTransform(referenceTransform_, referenceDrawn_, qNed);
    else if (qNed.allFinite())
        referenceDrawn_ = quat::normalized(qNed), referencePending_ = true;
}

void AttitudeView3D::setReferenceVisible(bool visible) {
    if (visible == referenceVisible_) return;
    referenceVisible_ = visible;
    if (visible && referencePending_) {
        referenceTransform_->setRotation(sceneRotation(referenceDrawn_));
        referencePending_ = false;
    }
    reference_->setEnabled(visible);
    requestFrames(1);
}

QString AttitudeView3D::glRenderer() const {
    const auto* caps = renderSettings_->renderCapabilities();
    if (caps && caps->isValid() && !caps->renderer().isEmpty()) return caps->renderer();
    return probeGlRenderer();
}

}  // namespace imu::ui
