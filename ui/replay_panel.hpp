#pragma once
// The transport of a replayed .tlog: play/pause, a time slider that seeks (the log's index
// makes it a binary search), speed 0.1x..10x or as fast as possible, log time and duration,
// damaged bytes skipped, and an in/out selection for export. It drives the ReplayLink directly
// (its controls are thread-safe); the views follow through the Vehicle as for any link.
#include <QWidget>
#include <memory>

#include "log/tlog_export.hpp"

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace imu::link {
class ReplayLink;
}

namespace imu::ui {

class ReplayPanel : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kRefreshMs = 100;
    explicit ReplayPanel(QWidget* parent = nullptr);

    // The link must outlive the attachment (detach() before the source stops).
    void attach(link::ReplayLink* link);
    void detach();
    link::ReplayLink* replayLink() const { return link_; }
    std::shared_ptr<const log::TlogFile> file() const;

    void play();
    void pause();
    void seek(double logSeconds);
    // 0.1..10, or 0 for as fast as possible.
    void setSpeed(double speed);
    // The export range: the in/out marks, open ends when unset.
    log::ExportRange selection() const { return selection_; }
    void setSelection(const log::ExportRange& range);

    QString timeText() const;
    QString damageText() const;
    void refresh();

  signals:
    // After every seek, from the log time before it to the one after.
    void seeked(double fromS, double toS);
    void exportRequested();

  private:
    void updateSelectionText();

    link::ReplayLink* link_ = nullptr;
    QPushButton* play_;
    QSlider* slider_;
    QLabel* time_;
    QComboBox* speed_;
    QPushButton* markIn_;
    QPushButton* markOut_;
    QLabel* selectionLabel_;
    QPushButton* export_;
    QLabel* damaged_;
    QTimer* timer_;
    log::ExportRange selection_;
};

}  // namespace imu::ui
