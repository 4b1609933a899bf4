#pragma once
// Records a MAVLink connection to a .tlog: on by default for every connection (not replays),
// both directions with microsecond Unix timestamps. The bytes are tapped on the link thread and
// buffered by core's TlogWriter, whose own thread writes and syncs every 250 ms: nothing here
// touches the disk on the GUI thread. An unwritable folder or a failing disk is shown in the
// status (statusChanged) and reported once per recording in a non-modal message box; the link
// keeps running either way.
#include <QObject>
#include <QString>
#include <cstdint>
#include <memory>

#include "ui/log_settings.hpp"

class QTimer;
class QWidget;

namespace imu::vehicle {
class MavlinkTelemetrySource;
class RecordingSession;
}  // namespace imu::vehicle

namespace imu::ui {

struct RecordingStatus {
    bool active = false;   // recording is armed: every frame goes to `path`
    bool created = false;  // the file exists (from the first frame on)
    QString path;          // the file (also after a failure, when known)
    std::uint64_t bytes = 0;
    std::uint64_t frames = 0;  // both directions
    std::uint64_t dropped = 0;
    QString error;  // empty while all is well
};

class RecordingController : public QObject {
    Q_OBJECT
  public:
    // Message boxes are parented to `window`.
    explicit RecordingController(QWidget* window);
    ~RecordingController() override;

    const LogSettings& settings() const { return settings_; }
    // Saves them; applies to the next recording.
    void setSettings(const LogSettings& settings);

    // The toolbar toggle: starts or stops recording the attached source now.
    void setEnabled(bool on);
    bool enabled() const { return enabled_; }

    // Records `source` (while enabled) until detach(). `linkSpec` names the file.
    void attach(vehicle::MavlinkTelemetrySource* source, const QString& linkSpec);
    void detach();

    RecordingStatus status() const;
    int messagesShown() const { return messagesShown_; }

  signals:
    void statusChanged(const imu::ui::RecordingStatus& status);

  private:
    void begin();
    void end();
    void poll();
    void report(const QString& error);

    QWidget* window_;
    LogSettings settings_;
    bool enabled_;
    vehicle::MavlinkTelemetrySource* source_ = nullptr;
    QString spec_;
    std::shared_ptr<vehicle::RecordingSession> session_;
    QString failedPath_;
    QString error_;
    bool reported_ = false;
    int messagesShown_ = 0;
    QTimer* poll_;
};

}  // namespace imu::ui
