#include "ui/link_status_bar.hpp"

#include <QFileInfo>
#include <QLabel>
#include <QLocale>

namespace imu::ui {

LinkStatusBar::LinkStatusBar(QWidget* parent) : QStatusBar(parent) {
    text_ = new QLabel(this);
    rates_ = new QLabel(this);
    loss_ = new QLabel(this);
    heartbeat_ = new QLabel(this);
    recording_ = new QLabel(tr("not recording"), this);
    addWidget(text_, 1);
    for (QLabel* l : {rates_, loss_, heartbeat_, recording_}) {
        l->setMinimumWidth(110);
        addPermanentWidget(l);
    }
}

void LinkStatusBar::refresh(const vehicle::LinkHealth& h, double heartbeatAgeS,
                            const QString& lastText) {
    // Numbers that change every frame, some in rich text: four times a second reads as live and
    // spares the text layout of the whole bar at display rate.
    if (sinceRefresh_.isValid() && sinceRefresh_.elapsed() < kRefreshIntervalMs) return;
    sinceRefresh_.start();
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
}

void LinkStatusBar::setRecording(bool active, const QString& path, quint64 bytes,
                                 const QString& error) {
    const QString name = QFileInfo(path).fileName();
    QString text;
    if (!error.isEmpty())
        text = tr("<span style='color:#c22'>&#9888; not recording: %1</span>")
                   .arg(error.toHtmlEscaped());
    else if (active)
        text = tr("<span style='color:#c22'>&#9679; REC</span> %1  %2")
                   .arg(name.toHtmlEscaped(), QLocale::system().formattedDataSize(
                                                  qint64(bytes), 1, QLocale::DataSizeSIFormat));
    else
        text = tr("not recording");
    if (text == recording_->text()) return;
    recording_->setText(text);
    recording_->setToolTip(path);
}

QString LinkStatusBar::recordingText() const {
    return recording_->text();
}

}  // namespace imu::ui
