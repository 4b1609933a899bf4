#include "ui/attitude_view_3d.hpp"

#include <QLabel>
#include <QMatrix3x3>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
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
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <Qt3DExtras/QForwardRenderer>
#include <Qt3DExtras/QOrbitCameraController>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DInput/QInputAspect>
#include <Qt3DInput/QInputSettings>
#include <Qt3DLogic/QLogicAspect>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QPaintedTextureImage>
#include <Qt3DRender/QRenderAspect>
#include <Qt3DRender/QRenderCapabilities>
#include <Qt3DRender/QRenderSettings>
#include <Qt3DRender/QTexture>
#include <cmath>

#include "math/quaternion.hpp"
#include "ui/scene_mesh.hpp"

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

// The palette row of scene::palette(), as the diffuse colours or as the specular grey levels.
class PaletteImage : public Qt3DRender::QPaintedTextureImage {
  public:
    enum class Channel { Diffuse, Specular };
    explicit PaletteImage(Channel channel) : channel_(channel) {
        setSize(QSize(int(scene::palette().size()), 1));
    }

  protected:
    void paint(QPainter* painter) override {
        int x = 0;
        for (const scene::Swatch& s : scene::palette()) {
            const QColor c = channel_ == Channel::Diffuse
                                 ? QColor(s.r, s.g, s.b)
                                 : QColor(s.specular, s.specular, s.specular);
            painter->fillRect(QRect(x++, 0, 1, 1), c);
        }
    }

  private:
    Channel channel_;
};

// As QAbstractTexture*: the material takes a texture only when the QVariant holds that type.
QVariant paletteTexture(PaletteImage::Channel channel) {
    auto* texture = new Qt3DRender::QTexture2D();
    texture->setMinificationFilter(Qt3DRender::QAbstractTexture::Nearest);
    texture->setMagnificationFilter(Qt3DRender::QAbstractTexture::Nearest);
    texture->addTextureImage(new PaletteImage(channel));
    return QVariant::fromValue<Qt3DRender::QAbstractTexture*>(texture);
}

// One material paints every opaque part: the colours come from the palette texture.
Qt3DRender::QMaterial* paletteMaterial() {
    auto* m = new Qt3DExtras::QDiffuseSpecularMaterial();
    m->setDiffuse(paletteTexture(PaletteImage::Channel::Diffuse));
    m->setSpecular(paletteTexture(PaletteImage::Channel::Specular));
    m->setAmbient(QColor(34, 36, 40));
    m->setShininess(40);
    return m;
}

// The board while its attitude is stale: flat grey, no colours to read as live.
Qt3DRender::QMaterial* staleMaterial(Qt3DCore::QNode* parent) {
    auto* m = new Qt3DExtras::QDiffuseSpecularMaterial(parent);
    m->setDiffuse(QColor(120, 122, 126));
    m->setAmbient(QColor(45, 46, 48));
    m->setSpecular(QColor(20, 20, 20));
    m->setShininess(5);
    return m;
}

Qt3DRender::QMaterial* referenceMaterial() {
    auto* m = new Qt3DExtras::QDiffuseSpecularMaterial();
    m->setAlphaBlendingEnabled(true);
    m->setDiffuse(QColor(255, 40, 210, 110));  // translucent magenta
    m->setAmbient(QColor(110, 10, 95));
    m->setSpecular(QColor(40, 40, 40));
    m->setShininess(10);
    return m;
}

Qt3DRender::QGeometryRenderer* toRenderer(const scene::Mesh& mesh) {
    const std::vector<float>& floats = mesh.data();
    QByteArray bytes(reinterpret_cast<const char*>(floats.data()),
                     qsizetype(floats.size() * sizeof(float)));
    auto* geometry = new Qt3DCore::QGeometry();
    auto* buffer = new Qt3DCore::QBuffer(geometry);
    buffer->setData(bytes);
    const uint stride = scene::Mesh::kFloatsPerVertex * sizeof(float);
    const auto attribute = [&](const QString& name, uint size, uint offset) {
        auto* a = new Qt3DCore::QAttribute(geometry);
        a->setName(name);
        a->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
        a->setVertexBaseType(Qt3DCore::QAttribute::Float);
        a->setVertexSize(size);
        a->setBuffer(buffer);
        a->setByteStride(stride);
        a->setByteOffset(offset);
        a->setCount(uint(mesh.vertexCount()));
        geometry->addAttribute(a);
    };
    attribute(Qt3DCore::QAttribute::defaultPositionAttributeName(), 3, 0);
    attribute(Qt3DCore::QAttribute::defaultNormalAttributeName(), 3, 3 * sizeof(float));
    attribute(Qt3DCore::QAttribute::defaultTextureCoordinateAttributeName(), 2, 6 * sizeof(float));
    auto* renderer = new Qt3DRender::QGeometryRenderer();
    renderer->setGeometry(geometry);
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    return renderer;
}

// One entity, one draw call: a mesh with its material (and a transform when it moves).
Qt3DCore::QEntity* addMeshEntity(Qt3DCore::QEntity* parent, const scene::Mesh& mesh,
                                 Qt3DRender::QMaterial* material,
                                 Qt3DCore::QTransform* transform = nullptr) {
    auto* e = new Qt3DCore::QEntity(parent);
    e->addComponent(toRenderer(mesh));
    e->addComponent(material);
    if (transform) e->addComponent(transform);
    return e;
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

// Qt3D's OpenGL renderer, not its RHI one (the Qt 6 default): in Qt 6.4 the RHI renderer samples
// a material's diffuse texture as black, and the scene's colours are a palette texture.
// QT3D_RENDERER is how Qt3D picks its renderer plugin; a user's choice is kept.
// Qt3DExtras::setupWindowSurface(OpenGL) then sets QSG_RHI_BACKEND itself, in every view's
// constructor. Set here first, that write replaces the variable's value in place; adding a new
// variable instead reallocates the environment's array under any thread reading it.
void selectQt3dRenderer() {
    if (qEnvironmentVariableIsEmpty("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
    if (qEnvironmentVariableIsEmpty("QSG_RHI_BACKEND")) qputenv("QSG_RHI_BACKEND", "opengl");
}

AttitudeView3D::AttitudeView3D(QWidget* parent) : QWidget(parent) {
    // What Qt3DExtras::Qt3DWindow sets up, except that the frame loop is ours (Manual run mode):
    // under Xvfb or without vsync, Qt3D's own loop runs its aspect jobs at 60 Hz even with
    // nothing to draw. The render aspect submits right after the jobs of each processFrame().
    selectQt3dRenderer();  // a no-op when main() or the tests called it first, as they should
    window_ = new QWindow();
    Qt3DExtras::setupWindowSurface(window_, Qt3DRender::API::OpenGL);
    // setupWindowSurface asks for 4x MSAA; on a software rasteriser that multiplies the fill cost
    // (a moving board cost 12.3 ms a frame at 400x300 with it, 5.1 ms without). It is set on the
    // window and on the default format, which Qt3D's RHI renderer takes its sample count from.
    if (isSoftwareGl(probeGlRenderer())) {
        const auto withoutMsaa = [](QSurfaceFormat format) {
            format.setSamples(0);
            return format;
        };
        window_->setFormat(withoutMsaa(window_->format()));
        QSurfaceFormat::setDefaultFormat(withoutMsaa(QSurfaceFormat::defaultFormat()));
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

    // Three entities, three draw calls: the board, the ground, and the reference board last, so
    // that the translucent one is drawn after the opaque parts it lets show through.
    Qt3DRender::QMaterial* opaque = paletteMaterial();
    addMeshEntity(root_, scene::groundMesh(), opaque);
    boardTransform_ = new Qt3DCore::QTransform();
    board_ = addMeshEntity(root_, scene::boardMesh(), opaque, boardTransform_);
    boardMaterial_ = opaque;
    staleMaterial_ = staleMaterial(root_);
    board_->setEnabled(false);  // no attitude yet: no board, rather than a level one
    referenceTransform_ = new Qt3DCore::QTransform();
    reference_ =
        addMeshEntity(root_, scene::referenceBoardMesh(), referenceMaterial(), referenceTransform_);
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
    layout->setSpacing(0);
    // Above the 3D window, not over it: a native window covers any widget put on top.
    banner_ = new QLabel(this);
    banner_->setObjectName(QStringLiteral("view3dBanner"));
    banner_->setAlignment(Qt::AlignCenter);
    banner_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    banner_->setStyleSheet(QStringLiteral(
        "QLabel { background: #4a4c50; color: #ffc85a; font-weight: bold; padding: 4px; }"));
    layout->addWidget(banner_);
    banner_->setText(status_.text);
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
        if (window_->isExposed()) {
            ++windowSystemRedraws_;
            requestFrames(started_ && framesRendered_ == 0 ? 3 : 1);
        }
    } else if (type == QEvent::Resize) {
        const QSize size = static_cast<QResizeEvent*>(event)->size();
        camera_->setAspectRatio(float(size.width()) / float(std::max(1, size.height())));
        ++windowSystemRedraws_;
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
    if (status_.freshness == AttitudeFreshness::None) setStatus({AttitudeFreshness::Live, {}});
    updateTransform(boardTransform_, drawn_, qNed);
}

QString AttitudeView3D::bannerText() const {
    return banner_->isVisibleTo(this) ? banner_->text() : QString();
}

void AttitudeView3D::setStatus(const AttitudeStatus& status) {
    if (status == status_) return;
    const AttitudeFreshness was = status_.freshness;
    status_ = status;
    banner_->setText(status.text);
    banner_->setVisible(status.freshness != AttitudeFreshness::Live);
    board_->setEnabled(status.freshness != AttitudeFreshness::None);
    const bool greyWas = was == AttitudeFreshness::Stale;
    const bool grey = status.freshness == AttitudeFreshness::Stale;
    if (grey != greyWas) {
        board_->removeComponent(grey ? boardMaterial_ : staleMaterial_);
        board_->addComponent(grey ? staleMaterial_ : boardMaterial_);
    }
    requestFrames(2);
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
