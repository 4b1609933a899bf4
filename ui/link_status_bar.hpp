#pragma once
// Link health at a glance: bytes/s, frames/s, loss, checksum errors, heartbeat age, recording.
#include <QElapsedTimer>
#include <QStatusBar>
#include <QString>

#include "vehicle/link_health.hpp"

namespace imu::ui {

class LiveLabel;

class LinkStatusBar : public QStatusBar {
    Q_OBJECT
  public:
    explicit LinkStatusBar(QWidget* parent = nullptr);
    // heartbeatAgeS < 0: no heartbeat yet.
    void refresh(const vehicle::LinkHealth& h, double heartbeatAgeS, const QString& lastText);
    // The recording field: "● REC name.tlog 1.2 MB", "not recording", or the error in red.
    void setRecording(bool active, const QString& path, quint64 bytes, const QString& error);
    QString recordingText() const;
    static constexpr int kRefreshIntervalMs = 250;

  private:
    LiveLabel* rates_;
    LiveLabel* loss_;
    LiveLabel* heartbeat_;
    LiveLabel* recording_;
    LiveLabel* text_;
    QElapsedTimer sinceRefresh_;
};

}  // namespace imu::ui
