#include "ui/main_window.hpp"

#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QSettings>
#include <QTimer>
#include <cmath>
#include <optional>

#include "geo/wmm.hpp"
#include "io/thread_name.hpp"
#include "math/units.hpp"
#include "ui/attitude_freshness.hpp"
#include "ui/attitude_panel.hpp"
#include "ui/attitude_view_3d.hpp"
#include "ui/calibration_wizard_transport.hpp"
#include "ui/connection_toolbar.hpp"
#include "ui/export_dialog.hpp"
#include "ui/forward_dialog.hpp"
#include "ui/gps_panel.hpp"
#include "ui/host_ekf_panel.hpp"
#include "ui/link_state_view.hpp"
#include "ui/link_status_bar.hpp"
#include "ui/log_settings.hpp"
#include "ui/message_inspector.hpp"
#include "ui/parameter_editor.hpp"
#include "ui/plot_panel.hpp"
#include "ui/recording_controller.hpp"
#include "ui/replay_panel.hpp"
#include "vehicle/clock.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"

namespace imu::ui {
namespace {

const QColor kRed(215, 40, 40), kGreen(30, 150, 50), kBlue(40, 80, 220);

std::vector<PlotSeriesSpec> xyz(const char* x, const char* y, const char* z) {
    return {{QStringLiteral("X"), x, kRed},
            {QStringLiteral("Y"), y, kGreen},
            {QStringLiteral("Z"), z, kBlue}};
}

}  // namespace

SourceFactory linkSourceFactory() {
    return [](const std::string& spec, vehicle::Vehicle& vehicle,
              std::string& error) -> std::unique_ptr<vehicle::TelemetrySource> {
        return vehicle::MavlinkTelemetrySource::fromSpec(spec, vehicle, error);
    };
}

MainWindow::MainWindow(vehicle::Vehicle& vehicle, SourceFactory factory, QWidget* parent)
    : QMainWindow(parent), vehicle_(vehicle), factory_(std::move(factory)) {
    setWindowTitle(tr("imustation"));
    // Loading the magnetic model reads files: keep it off the GUI thread.
    modelLoader_ = std::thread([this] {
        io::nameThisThread("imu-wmm");
        geo::WorldMagneticModel::shared();
        modelReady_ = true;
    });

    toolbar_ = new ConnectionToolbar(this);
    addToolBar(Qt::TopToolBarArea, toolbar_);
    statusBar_ = new LinkStatusBar(this);
    setStatusBar(statusBar_);
    view3d_ = new AttitudeView3D(this);
    setCentralWidget(view3d_);
    buildFileMenu();
    buildLogDocks();
    buildDocks();
    resize(1560, 960);
    restoreLayout();
    replayDock_->hide();  // shown while a log is replayed

    connect(toolbar_, &ConnectionToolbar::connectRequested, this, [this](const QString& spec) {
        QString error;
        if (!connectTo(spec, &error)) statusBar_->showMessage(error, 8000);
    });
    connect(toolbar_, &ConnectionToolbar::disconnectRequested, this, &MainWindow::disconnectSource);
    connect(toolbar_->forwardAction(), &QAction::triggered, this, &MainWindow::editForwards);
    setForwardTargets(QSettings().value(QStringLiteral("link/forwards")).toStringList(), false);

    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    timer_->setInterval(kDisplayIntervalMs);
    connect(timer_, &QTimer::timeout, this, &MainWindow::tick);
    timer_->start();
    sinceLast_.start();
}

MainWindow::~MainWindow() {
    disconnectSource();
    if (modelLoader_.joinable()) modelLoader_.join();
}

void MainWindow::buildFileMenu() {
    fileMenu_ = menuBar()->addMenu(tr("&File"));
    fileMenu_->addAction(tr("&Open log..."), QKeySequence::Open, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open a telemetry log"), recording_->settings().folder,
            tr("Telemetry logs (*.tlog);;All files (*)"));
        if (path.isEmpty()) return;
        QString error;
        if (!openLog(path, &error)) statusBar_->showMessage(error, 8000);
    });
    exportAction_ =
        fileMenu_->addAction(tr("&Export log..."), this, [this] { openExportDialog(); });
    exportAction_->setEnabled(false);
    fileMenu_->addSeparator();
    fileMenu_->addAction(tr("Log &settings..."), this, [this] {
        LogSettingsDialog dialog(recording_->settings(), this);
        if (dialog.exec() != QDialog::Accepted) return;
        recording_->setSettings(dialog.settings());
        toolbar_->recordAction()->setChecked(dialog.settings().recordByDefault);
    });
    fileMenu_->addSeparator();
    fileMenu_->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::buildLogDocks() {
    recording_ = new RecordingController(this);
    connect(recording_, &RecordingController::statusChanged, this,
            [this](const RecordingStatus& r) {
                statusBar_->setRecording(r.active, r.created, r.path, r.bytes, r.error);
            });
    QAction* record = toolbar_->recordAction();
    record->setChecked(recording_->enabled());
    connect(record, &QAction::toggled, recording_, &RecordingController::setEnabled);

    replay_ = new ReplayPanel(this);
    replayDock_ = new QDockWidget(tr("Replay"), this);
    replayDock_->setObjectName(QStringLiteral("replayDock"));
    replayDock_->setWidget(replay_);
    addDockWidget(Qt::TopDockWidgetArea, replayDock_);
    connect(replay_, &ReplayPanel::exportRequested, this, [this] { openExportDialog(); });
    // A jump in the log restarts the plots: going back, their time would run backwards; going
    // forward, the gap would be drawn as a straight line.
    connect(replay_, &ReplayPanel::seeked, this, [this](double from, double to) {
        if (to < from || to - from > kSeekClearsPlotsS) vehicle_.series().clear();
    });
}

void MainWindow::buildDocks() {
    const auto dock = [this](const QString& title, const QString& name, QWidget* w,
                             Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    attitude_ = new AttitudePanel(this);
    QDockWidget* attitudeDock =
        dock(tr("Attitude"), QStringLiteral("attitudeDock"), attitude_, Qt::LeftDockWidgetArea);
    gps_ = new GpsPanel(this);
    QDockWidget* gpsDock =
        dock(tr("GPS"), QStringLiteral("gpsDock"), gps_, Qt::RightDockWidgetArea);
    inspector_ = new MessageInspector(this);
    QDockWidget* inspectorDock =
        dock(tr("Messages"), QStringLiteral("messagesDock"), inspector_, Qt::RightDockWidgetArea);
    params_ = new ParameterEditor(vehicle_, this);
    QDockWidget* paramsDock =
        dock(tr("Parameters"), QStringLiteral("parametersDock"), params_, Qt::RightDockWidgetArea);
    // GPS, messages and parameters share the right column as tabs: each gets its full height.
    tabifyDockWidget(gpsDock, inspectorDock);
    tabifyDockWidget(inspectorDock, paramsDock);
    hostEkf_ = new HostEkfPanel(vehicle_, view3d_, this);
    QDockWidget* hostEkfDock =
        dock(tr("Host EKF"), QStringLiteral("hostEkfDock"), hostEkf_, Qt::RightDockWidgetArea);
    tabifyDockWidget(paramsDock, hostEkfDock);
    gpsDock->raise();
    (void)attitudeDock;

    namespace s = vehicle::series;
    struct PlotDef {
        QString title, name, unit;
        double scale;
        std::vector<PlotSeriesSpec> series;
    };
    const std::vector<PlotDef> defs = {
        {tr("Euler angles"),
         QStringLiteral("plotEuler"),
         tr("deg"),
         units::kDegPerRad,
         {{tr("roll"), s::kRoll, kRed},
          {tr("pitch"), s::kPitch, kGreen},
          {tr("yaw"), s::kYaw, kBlue}}},
        {tr("Body rates"), QStringLiteral("plotRates"), tr("deg/s"), units::kDegPerRad,
         xyz(s::kRateX, s::kRateY, s::kRateZ)},
        {tr("Accelerometer"), QStringLiteral("plotAccel"), tr("m/s²"), 1.0,
         xyz(s::kAccelX, s::kAccelY, s::kAccelZ)},
        {tr("Magnetometer (calibrated)"), QStringLiteral("plotMag"), tr("µT"), 1.0,
         xyz(s::kMagX, s::kMagY, s::kMagZ)},
        {tr("Magnetometer (raw)"), QStringLiteral("plotMagRaw"), tr("counts"), 1.0,
         xyz(s::kMagRawX, s::kMagRawY, s::kMagRawZ)},
        {tr("Gyro bias (EKF)"), QStringLiteral("plotBias"), tr("deg/s"), units::kDegPerRad,
         xyz(s::kBiasX, s::kBiasY, s::kBiasZ)},
    };
    QDockWidget* first = nullptr;
    QDockWidget* second = nullptr;
    for (std::size_t i = 0; i < defs.size(); ++i) {
        const auto& d = defs[i];
        auto* plot = new PlotPanel(vehicle_.series(), d.unit, d.scale, d.series, this);
        plots_.push_back(plot);
        QDockWidget* pd = dock(d.title, d.name, plot, Qt::BottomDockWidgetArea);
        // Two plots side by side, the others tabbed behind them.
        if (i == 0)
            first = pd;
        else if (i == 1) {
            splitDockWidget(first, pd, Qt::Horizontal);
            second = pd;
        } else
            tabifyDockWidget(i % 2 == 0 ? first : second, pd);
    }
    first->raise();
    second->raise();
    resizeDocks({attitudeDock}, {430}, Qt::Horizontal);
    resizeDocks({gpsDock}, {440}, Qt::Horizontal);
    resizeDocks({first}, {300}, Qt::Vertical);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
    view->addSeparator();
    view->addAction(tr("Reset 3D camera"), this, [this] { view3d_->resetCamera(); });

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    tools->addAction(tr("Calibrate magnetometer..."), this, [this] {
        openCalibrationWizard(this, vehicle_, [this] {
            return dynamic_cast<vehicle::MavlinkTelemetrySource*>(source_.get());
        });
    });
}

bool MainWindow::connectTo(const QString& spec, QString* error) {
    disconnectSource();
    std::string why;
    auto source = factory_ ? factory_(spec.toStdString(), vehicle_, why) : nullptr;
    if (!source) {
        if (error) *error = QString::fromStdString(why);
        showRefused(QString::fromStdString(why));
        return false;
    }
    if (auto* mavlink = dynamic_cast<vehicle::MavlinkTelemetrySource*>(source.get());
        mavlink && !mavlink->isReplay()) {
        std::vector<link::ForwardTarget> targets;
        for (const QString& t : forwards_)
            if (auto target = link::parseForwardTarget(t.toStdString(), why))
                targets.push_back(*target);
        mavlink->setForwards(std::move(targets));
    }
    vehicle_.state().clear();
    vehicle_.series().clear();
    // A live link is recorded from its first byte: a device that speaks at once is sent the
    // parameter request within milliseconds of start(), so the tap is in place before.
    auto* live = dynamic_cast<vehicle::MavlinkTelemetrySource*>(source.get());
    if (live && !live->isReplay()) recording_->attach(live, spec);
    if (!source->start(why)) {
        recording_->detach();
        if (error) *error = QString::fromStdString(why);
        showRefused(QString::fromStdString(why));
        return false;
    }
    source_ = std::move(source);
    spec_ = spec;
    toolbar_->setSpec(spec);
    vehicle::LinkHealth connecting;
    connecting.state = vehicle::LinkState::Connecting;
    toolbar_->setState(describeLinkState(connecting, -1, spec));
    attachLogs();
    return true;
}

void MainWindow::attachLogs() {
    auto* mavlink = dynamic_cast<vehicle::MavlinkTelemetrySource*>(source_.get());
    if (!mavlink) return;
    if (link::ReplayLink* replay = mavlink->replayLink()) {
        // A replay is never recorded.
        toolbar_->setRecordingAllowed(false);
        replay_->attach(replay);
        replayDock_->show();
        replayDock_->raise();
        exportAction_->setEnabled(true);
        setWindowTitle(tr("imustation — %1").arg(QFileInfo(spec_.mid(7)).fileName()));
    }  // a live link's recording was attached before it started (connectTo)
}

void MainWindow::detachLogs() {
    recording_->detach();
    toolbar_->setRecordingAllowed(true);
    replay_->detach();
    exportAction_->setEnabled(false);
    setWindowTitle(tr("imustation"));
}

bool MainWindow::openLog(const QString& path, QString* error) {
    return connectTo(QStringLiteral("replay:") + path, error);
}

ExportDialog* MainWindow::openExportDialog() {
    const auto file = replay_->file();
    if (!file) return nullptr;
    auto* dialog = new ExportDialog(file, replay_->selection(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowModality(Qt::NonModal);
    dialog->show();
    return dialog;
}

void MainWindow::disconnectSource() {
    if (!source_) return;
    detachLogs();
    source_->stop();
    source_.reset();
    toolbar_->setState(describeLinkState({}, -1, QString()));
}

bool MainWindow::setForwardTargets(const QStringList& targets, bool remember, QString* error) {
    const QString wrong = ForwardDialog::check(targets);
    if (!wrong.isEmpty()) {
        if (error) *error = wrong;
        return false;
    }
    forwards_ = targets;
    if (remember) QSettings().setValue(QStringLiteral("link/forwards"), targets);
    toolbar_->setForwardCount(int(targets.size()));
    return true;
}

std::vector<link::ForwardPeerCounters> MainWindow::forwardCounters() const {
    const auto* mavlink = dynamic_cast<const vehicle::MavlinkTelemetrySource*>(source_.get());
    return mavlink ? mavlink->forwardCounters() : std::vector<link::ForwardPeerCounters>{};
}

void MainWindow::editForwards() {
    ForwardDialog dialog(forwards_, this);
    if (dialog.exec() != QDialog::Accepted) return;
    setForwardTargets(dialog.targets(), true);
    if (source_) {
        QString error;
        if (!connectTo(spec_, &error)) statusBar_->showMessage(error, 8000);
    }
}

void MainWindow::showRefused(const QString& why) {
    LinkStateView view = describeLinkState({}, -1, QString());
    view.detail = why;
    view.explanation = why;
    toolbar_->setState(view);
}

double MainWindow::chooseDeclination(const vehicle::VehicleSnapshot& s, QString& source) const {
    std::optional<double> magDecDeg, wmmAtFix;
    if (const auto it = s.parameters.find("MAG_DEC"); it != s.parameters.end())
        magDecDeg = double(it->second.value);
    if (const auto& field = gps_->fieldAtFix()) wmmAtFix = field->declinationRad;
    const DeclinationChoice choice = ui::chooseDeclination(magDecDeg, wmmAtFix);
    source = choice.source;
    return choice.rad;
}

void MainWindow::tick() {
    const double intervalMs = sinceLast_.nsecsElapsed() * 1e-6;
    sinceLast_.restart();
    QElapsedTimer work;
    work.start();

    const double now = vehicle::monotonicSeconds();
    const vehicle::VehicleSnapshot s = vehicle_.state().snapshot();
    // Hidden views and docks (closed, or tabbed behind another) skip their work.
    // Never a level board that was not received; greyed when the attitude stopped coming.
    if (view3d_->isVisible()) {
        view3d_->setStatus(attitudeStatus(s.attitude, now));
        if (s.attitude.received()) view3d_->setAttitude(s.attitude.value.q);
    }
    hostEkf_->refresh(now);  // the host EKF steps even while its dock is hidden
    gps_->refresh(s, now, modelReady_);
    QString declinationSource;
    const double declination = chooseDeclination(s, declinationSource);
    if (attitude_->isVisible()) attitude_->refresh(s, now, declination, declinationSource);
    for (PlotPanel* p : plots_) p->refresh(now);
    params_->refresh(s, now);
    if (refreshes_ % 8 == 0) inspector_->refresh(vehicle_.messages().snapshot(now));

    vehicle::LinkHealth health = vehicle_.linkHealth();
    if (source_ && health.state == vehicle::LinkState::Disconnected)
        health.state = vehicle::LinkState::Connecting;  // started, not reported yet
    const LinkStateView linkView = describeLinkState(health, s.heartbeat.age(now), spec_);
    if (source_) toolbar_->setState(linkView);
    const QString lastText = s.statusTexts.empty()
                                 ? QString()
                                 : QStringLiteral("[%1] %2")
                                       .arg(s.statusTexts.back().severity)
                                       .arg(QString::fromStdString(s.statusTexts.back().text));
    statusBar_->refresh(health, s.heartbeat.age(now), lastText, linkView);
    ++refreshes_;
    if (recordStats_) {
        stats_.refreshMs.push_back(work.nsecsElapsed() * 1e-6);
        stats_.intervalMs.push_back(intervalMs);
    }
}

void MainWindow::saveLayout() {
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState(kLayoutVersion));
    settings.setValue(QStringLiteral("mainWindow/lastSpec"), spec_);
}

void MainWindow::restoreLayout() {
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray());
    // A layout saved by a version with other docks is ignored (restoreState checks the number).
    restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray(), kLayoutVersion);
}

void MainWindow::closeEvent(QCloseEvent* e) {
    saveLayout();
    disconnectSource();
    QMainWindow::closeEvent(e);
}

}  // namespace imu::ui
