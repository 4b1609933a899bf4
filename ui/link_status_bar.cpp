#include "ui/link_status_bar.hpp"

#include <QFileInfo>
#include <QLocale>

#include "ui/live_label.hpp"

namespace imu::ui {

namespace {

const QColor kBad(0xcc, 0x22, 0x22), kGood(0x1a, 0x8a, 0x2a);

}  // namespace

LinkStatusBar::LinkStatusBar(QWidget* parent) : QStatusBar(parent) {
    text_ = new LiveLabel(QString(), this);
    state_ = new LiveLabel(tr("● failed: connection refused"), this);
    state_->setText(tr("● disconnected"), QColor(0x88, 0x88, 0x88));
    rates_ = new LiveLabel(tr("9999.9 kB/s  9999 frames/s"), this);
    loss_ = new LiveLabel(tr("loss 100.0 %  crc err 99999"), this);
    heartbeat_ = new LiveLabel(tr("heartbeat 999.9 s"), this);
    recording_ = new LiveLabel(
        tr("● REC imustation-20261214-021033-tcp_127.0.0.1_45299.tlog 999.9 kB"), this);
    recording_->setText(tr("not recording"));
    addWidget(text_, 1);
    for (LiveLabel* l : {state_, rates_, loss_, heartbeat_, recording_}) addPermanentWidget(l);
}

void LinkStatusBar::refresh(const vehicle::LinkHealth& h, double heartbeatAgeS,
                            const QString& lastText, const LinkStateView& view) {
    // Numbers that change every frame: four times a second reads as live.
    if (sinceRefresh_.isValid() && sinceRefresh_.elapsed() < kRefreshIntervalMs) return;
    sinceRefresh_.start();
    state_->setText(QStringLiteral("● ") + view.headline, view.color);
    if (view.explanation.isEmpty())
        text_->setText(lastText);
    else
        text_->setText(view.explanation, view.color);
    rates_->setText(
        tr("%1 kB/s  %2 frames/s").arg(h.bytesPerS / 1000, 0, 'f', 1).arg(h.framesPerS, 0, 'f', 0));
    const bool lossy = h.lossPercent > 1 || h.checksumErrors > 0;
    loss_->setText(tr("loss %1 %  crc err %2").arg(h.lossPercent, 0, 'f', 1).arg(h.checksumErrors),
                   lossy ? kBad : kGood);
    if (heartbeatAgeS < 0)
        heartbeat_->setText(tr("no heartbeat"), kBad);
    else
        heartbeat_->setText(tr("heartbeat %1 s").arg(heartbeatAgeS, 0, 'f', 1),
                            heartbeatAgeS > 3 ? kBad : kGood);
}

void LinkStatusBar::setRecording(bool active, bool created, const QString& path, quint64 bytes,
                                 const QString& error) {
    if (!error.isEmpty())
        recording_->setText(tr("⚠ not recording: %1").arg(error), kBad);
    else if (active && !created)
        recording_->setText(tr("recording from the first frame"), QColor(0x88, 0x88, 0x88));
    else if (active)
        recording_->setText(
            tr("● REC %1  %2")
                .arg(QFileInfo(path).fileName(), QLocale::system().formattedDataSize(
                                                     qint64(bytes), 1, QLocale::DataSizeSIFormat)),
            kBad);
    else
        recording_->setText(tr("not recording"));
    recording_->setToolTip(path);
}

QString LinkStatusBar::stateText() const {
    return state_->text();
}

QString LinkStatusBar::messageText() const {
    return text_->text();
}

QString LinkStatusBar::recordingText() const {
    return recording_->text();
}

}  // namespace imu::ui
