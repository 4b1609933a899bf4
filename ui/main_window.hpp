#pragma once
// The ground station window: the 3D view in the middle, every panel in a dock the user can move,
// the layout remembered with QSettings. One 30 Hz timer reads the vehicle and refreshes what is
// visible; the GUI thread never touches the link.
#include <QElapsedTimer>
#include <QMainWindow>
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "link/mavlink_forwarder.hpp"
#include "vehicle/telemetry_source.hpp"
#include "vehicle/vehicle.hpp"

class QAction;
class QMenu;
class QDockWidget;
class QTimer;

namespace imu::ui {

class AttitudePanel;
class AttitudeView3D;
class ConnectionToolbar;
class ExportDialog;
class GpsPanel;
class HostEkfPanel;
class LinkStatusBar;
class MessageInspector;
class ParameterEditor;
class PlotPanel;
class RecordingController;
class ReplayPanel;

// Makes the source for a connection spec ("synthetic:100", "tcp:host:port", ...), or says why not.
using SourceFactory = std::function<std::unique_ptr<vehicle::TelemetrySource>(
    const std::string& spec, vehicle::Vehicle& vehicle, std::string& error)>;

// The user's links: serial, TCP and UDP specs through the MAVLink telemetry source.
SourceFactory linkSourceFactory();

struct FrameStats {
    std::vector<double> refreshMs;   // time spent in one display refresh
    std::vector<double> intervalMs;  // time between two refreshes
};

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    static constexpr int kDisplayIntervalMs = 33;
    // A replay seek forward by more than this clears the plots (a backward one always does).
    static constexpr double kSeekClearsPlotsS = 2.0;
    // Bump whenever the docks or their default arrangement change: saved layouts of another
    // version are not restored.
    static constexpr int kLayoutVersion = 4;

    MainWindow(vehicle::Vehicle& vehicle, SourceFactory factory, QWidget* parent = nullptr);
    ~MainWindow() override;

    bool connectTo(const QString& spec, QString* error = nullptr);

    // MAVLink forward peers ("udp:HOST:PORT") of the next connections; `remember` keeps them in
    // the settings for the next start. False (and `error`) when one is malformed.
    bool setForwardTargets(const QStringList& targets, bool remember, QString* error = nullptr);
    const QStringList& forwardTargets() const { return forwards_; }
    // The forward peers' counters of the current connection (empty when none).
    std::vector<link::ForwardPeerCounters> forwardCounters() const;
    void disconnectSource();

    // Logs (issue 7): live connections are recorded; a .tlog opens as a replay link.
    bool openLog(const QString& path, QString* error = nullptr);  // = connectTo("replay:PATH")
    // The export dialog for the replayed log (null when none is open); shown, not modal.
    ExportDialog* openExportDialog();
    RecordingController* recording() const { return recording_; }
    ReplayPanel* replayPanel() const { return replay_; }
    QDockWidget* replayDock() const { return replayDock_; }
    LinkStatusBar* linkStatusBar() const { return statusBar_; }
    ConnectionToolbar* connectionToolbar() const { return toolbar_; }

    AttitudePanel* attitudePanel() const { return attitude_; }
    GpsPanel* gpsPanel() const { return gps_; }
    HostEkfPanel* hostEkfPanel() const { return hostEkf_; }
    ParameterEditor* parameterEditor() const { return params_; }
    MessageInspector* messageInspector() const { return inspector_; }
    const std::vector<PlotPanel*>& plots() const { return plots_; }
    AttitudeView3D* view3d() const { return view3d_; }
    unsigned long refreshCount() const { return refreshes_; }
    FrameStats& frameStats() { return stats_; }
    void setRecordFrameStats(bool on) { recordStats_ = on; }

  protected:
    void closeEvent(QCloseEvent* e) override;

  private:
    void buildFileMenu();
    void editForwards();
    void buildLogDocks();
    void buildDocks();
    void attachLogs();
    void detachLogs();
    void tick();
    // A connection that could not even start (malformed spec, unreadable log): said in the toolbar.
    void showRefused(const QString& why);
    void saveLayout();
    void restoreLayout();
    double chooseDeclination(const vehicle::VehicleSnapshot& s, QString& source) const;

    vehicle::Vehicle& vehicle_;
    SourceFactory factory_;
    std::unique_ptr<vehicle::TelemetrySource> source_;
    QString spec_;
    QStringList forwards_;
    ConnectionToolbar* toolbar_;
    LinkStatusBar* statusBar_;
    AttitudeView3D* view3d_;
    AttitudePanel* attitude_ = nullptr;
    GpsPanel* gps_ = nullptr;
    HostEkfPanel* hostEkf_ = nullptr;
    MessageInspector* inspector_ = nullptr;
    ParameterEditor* params_ = nullptr;
    std::vector<PlotPanel*> plots_;
    QMenu* fileMenu_ = nullptr;
    RecordingController* recording_ = nullptr;
    ReplayPanel* replay_ = nullptr;
    QDockWidget* replayDock_ = nullptr;
    QAction* exportAction_ = nullptr;
    QTimer* timer_;
    QElapsedTimer sinceLast_;
    unsigned long refreshes_ = 0;
    bool recordStats_ = false;
    FrameStats stats_;
    std::atomic<bool> modelReady_{false};
    std::thread modelLoader_;
};

}  // namespace imu::ui
