#include "ui/replay_panel.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QTimer>
#include <cmath>

#include "link/replay_link.hpp"

namespace imu::ui {
namespace {

QString clock(double s) {
    const long total = long(std::floor(std::max(0.0, s)));
    const int tenths = int(std::floor((s - double(total)) * 10));
    return total >= 3600 ? QStringLiteral("%1:%2:%3.%4")
                               .arg(total / 3600)
                               .arg(total / 60 % 60, 2, 10, QLatin1Char('0'))
                               .arg(total % 60, 2, 10, QLatin1Char('0'))
                               .arg(tenths)
                         : QStringLiteral("%1:%2.%3")
                               .arg(total / 60)
                               .arg(total % 60, 2, 10, QLatin1Char('0'))
                               .arg(tenths);
}

}  // namespace

ReplayPanel::ReplayPanel(QWidget* parent) : QWidget(parent) {
    play_ = new QPushButton(tr("Pause"), this);
    play_->setMinimumWidth(70);
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setMinimumWidth(300);
    slider_->setToolTip(tr("Log time: drag or click to seek"));
    time_ = new QLabel(this);
    time_->setMinimumWidth(250);
    speed_ = new QComboBox(this);
    for (double s : {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0})
        speed_->addItem(QStringLiteral("%1x").arg(s), s);
    speed_->addItem(tr("max"), link::ReplayLink::kAsFastAsPossible);
    speed_->setCurrentIndex(speed_->findData(1.0));
    speed_->setToolTip(tr("Replay speed (max: as fast as possible)"));
    markIn_ = new QPushButton(tr("In"), this);
    markIn_->setToolTip(tr("Start the export selection at the current log time"));
    markOut_ = new QPushButton(tr("Out"), this);
    markOut_->setToolTip(tr("End the export selection at the current log time"));
    selectionLabel_ = new QLabel(this);
    export_ = new QPushButton(tr("Export..."), this);
    damaged_ = new QLabel(this);

    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(6, 2, 6, 2);
    row->addWidget(play_);
    row->addWidget(slider_, 1);
    row->addWidget(time_);
    row->addWidget(new QLabel(tr("Speed"), this));
    row->addWidget(speed_);
    row->addSpacing(10);
    row->addWidget(markIn_);
    row->addWidget(markOut_);
    row->addWidget(selectionLabel_);
    row->addWidget(export_);
    row->addSpacing(10);
    row->addWidget(damaged_);

    connect(play_, &QPushButton::clicked, this, [this] {
        if (!link_) return;
        if (link_->playing() && !link_->atEnd())
            pause();
        else
            play();
    });
    connect(slider_, &QSlider::sliderReleased, this, [this] { seek(slider_->value() * 1e-3); });
    connect(slider_, &QSlider::valueChanged, this, [this](int v) {
        if (!slider_->isSliderDown()) seek(v * 1e-3);  // a click on the groove, the keyboard
    });
    connect(speed_, &QComboBox::currentIndexChanged, this, [this] {
        if (link_) link_->setSpeed(speed_->currentData().toDouble());
    });
    connect(markIn_, &QPushButton::clicked, this, [this] {
        if (!link_) return;
        log::ExportRange r = selection_;
        r.fromS = link_->logTime();
        if (r.toS && *r.toS < *r.fromS) r.toS.reset();
        setSelection(r);
    });
    connect(markOut_, &QPushButton::clicked, this, [this] {
        if (!link_) return;
        log::ExportRange r = selection_;
        r.toS = link_->logTime();
        if (r.fromS && *r.fromS > *r.toS) r.fromS.reset();
        setSelection(r);
    });
    connect(export_, &QPushButton::clicked, this, &ReplayPanel::exportRequested);

    timer_ = new QTimer(this);
    timer_->setInterval(kRefreshMs);
    connect(timer_, &QTimer::timeout, this, &ReplayPanel::refresh);
    detach();
}

void ReplayPanel::attach(link::ReplayLink* link) {
    link_ = link;
    selection_ = {};
    if (link_) link_->setSpeed(speed_->currentData().toDouble());
    for (QWidget* w :
         std::initializer_list<QWidget*>{play_, slider_, speed_, markIn_, markOut_, export_})
        w->setEnabled(link_ != nullptr);
    {
        const QSignalBlocker block(slider_);
        const double duration = link_ ? link_->durationS() : 0.0;
        slider_->setRange(0, int(std::lround(duration * 1000)));
        slider_->setSingleStep(100);
        slider_->setPageStep(std::max(1000, int(duration * 100)));  // a tenth of the log
        slider_->setValue(0);
    }
    updateSelectionText();
    refresh();
    if (link_)
        timer_->start();
    else
        timer_->stop();
}

void ReplayPanel::detach() {
    attach(nullptr);
}

std::shared_ptr<const log::TlogFile> ReplayPanel::file() const {
    return link_ ? link_->file() : nullptr;
}

void ReplayPanel::play() {
    if (!link_) return;
    if (link_->atEnd()) seek(0);
    link_->play();
    refresh();
}

void ReplayPanel::pause() {
    if (!link_) return;
    link_->pause();
    refresh();
}

void ReplayPanel::seek(double logSeconds) {
    if (!link_) return;
    const double from = link_->logTime();
    link_->seek(logSeconds);
    const double to = link_->logTime();
    refresh();
    emit seeked(from, to);
}

void ReplayPanel::setSpeed(double speed) {
    const int i = speed_->findData(speed);
    if (i >= 0)
        speed_->setCurrentIndex(i);  // sets the link's speed
    else if (link_)
        link_->setSpeed(speed);
}

void ReplayPanel::setSelection(const log::ExportRange& range) {
    selection_ = range;
    updateSelectionText();
}

void ReplayPanel::updateSelectionText() {
    if (!selection_.fromS && !selection_.toS) {
        selectionLabel_->setText(tr("whole log"));
        return;
    }
    selectionLabel_->setText(
        QStringLiteral("%1 – %2").arg(selection_.fromS ? clock(*selection_.fromS) : tr("start"),
                                      selection_.toS ? clock(*selection_.toS) : tr("end")));
}

QString ReplayPanel::timeText() const {
    return time_->text();
}

QString ReplayPanel::damageText() const {
    return damaged_->text();
}

void ReplayPanel::refresh() {
    if (!link_) {
        time_->setText(tr("no log open (File > Open log...)"));
        damaged_->clear();
        play_->setText(tr("Play"));
        return;
    }
    const double t = link_->logTime();
    const double duration = link_->durationS();
    const bool atEnd = link_->atEnd();
    const bool playing = link_->playing() && !atEnd;
    play_->setText(playing ? tr("Pause") : tr("Play"));
    time_->setText(
        QStringLiteral("%1 / %2  %3")
            .arg(clock(t), clock(duration),
                 atEnd ? tr("(end)")
                       : QString::fromStdString(log::isoTimeUtc(link_->logTimeUs())).left(21)));
    if (!slider_->isSliderDown()) {
        const QSignalBlocker block(slider_);
        slider_->setValue(int(std::lround(t * 1000)));
    }
    if (const auto file = link_->file()) {
        const log::TlogScanReport& r = file->report();
        damaged_->setText(r.clean() ? tr("%1 records, no damage").arg(file->size())
                                    : tr("<span style='color:#c22'>%1 damaged bytes skipped</span>")
                                          .arg(r.bytesSkipped));
        damaged_->setToolTip(QString::fromStdString(r.summary()));
    }
}

}  // namespace imu::ui
