#include "ui/link_status_bar.hpp"

#include <QLabel>

namespace imu::ui {

LinkStatusBar::LinkStatusBar(QWidget* parent) : QStatusBar(parent) {
    text_ = new QLabel(this);
    rates_ = new QLabel(this);
    loss_ = new QLabel(this);
    heartbeat_ = new QLabel(this);
    recording_ = new QLabel(this);
    addWidget(text_, 1);
    for (QLabel* l : {rates_, loss_, heartbeat_, recording_}) {
        l->setMinimumWidth(110);
        addPermanentWidget(l);
    }
}

void LinkStatusBar::refresh(const vehicle::LinkHealth& h, double heartbeatAgeS,
                            const QString& lastText) {
    text_->setText(lastText);
    rates_->setText(
        tr("%1 kB/s  %2 frames/s").arg(h.bytesPerS / 1000, 0, 'f', 1).arg(h.framesPerS, 0, 'f', 0));
    const bool lossy = h.lossPercent > 1 || h.checksumErrors > 0;
    loss_->setText(tr("<span style='color:%1'>loss %2 %  crc err %3</span>")
                       .arg(lossy ? "#c22" : "#1a8a2a")
                       .arg(h.lossPercent, 0, 'f', 1)
                       .arg(h.checksumErrors));
    if (heartbeatAgeS < 0)
        heartbeat_->setText(tr("<span style='color:#c22'>no heartbeat</span>"));
    else
        heartbeat_->setText(tr("<span style='color:%1'>heartbeat %2 s</span>")
                                .arg(heartbeatAgeS > 3 ? "#c22" : "#1a8a2a")
                                .arg(heartbeatAgeS, 0, 'f', 1));
    recording_->setText(h.recording ? tr("<span style='color:#c22'>&#9679; REC</span> %1")
                                          .arg(QString::fromStdString(h.recordingPath))
                                    : tr("not recording"));
}

}  // namespace imu::ui
