#pragma once
// Link health at a glance: bytes/s, frames/s, loss, checksum errors, heartbeat age, recording.
#include <QElapsedTimer>
#include <QStatusBar>
#include <QString>

#include "ui/link_state_view.hpp"
#include "vehicle/link_health.hpp"

namespace imu::ui {

class LiveLabel;

class LinkStatusBar : public QStatusBar {
    Q_OBJECT
  public:
    explicit LinkStatusBar(QWidget* parent = nullptr);
    // heartbeatAgeS < 0: no heartbeat yet. When the link is not well, the left field explains
    // why (view.explanation) instead of showing the vehicle's last text.
    void refresh(const vehicle::LinkHealth& h, double heartbeatAgeS, const QString& lastText,
                 const LinkStateView& view);
    // The recording field: "● REC name.tlog 1.2 MB" once the file exists, "recording from the
    // first frame" while armed, "not recording", or the error in red.
    void setRecording(bool active, bool created, const QString& path, quint64 bytes,
                      const QString& error);
    QString recordingText() const;
    QString stateText() const;
    QString messageText() const;
    static constexpr int kRefreshIntervalMs = 250;

  private:
    LiveLabel* state_;
    LiveLabel* rates_;
    LiveLabel* loss_;
    LiveLabel* heartbeat_;
    LiveLabel* recording_;
    LiveLabel* text_;
    QElapsedTimer sinceRefresh_;
};

}  // namespace imu::ui
