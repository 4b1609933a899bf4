#include "ui/plot_panel.hpp"

#include <qcustomplot.h>
#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

namespace imu::ui {

PlotPanel::PlotPanel(const vehicle::SeriesStore& store, QString unit, double scale,
                     std::vector<PlotSeriesSpec> series, QWidget* parent)
    : QWidget(parent),
      store_(store),
      unit_(std::move(unit)),
      scale_(scale),
      specs_(std::move(series)) {
    plot_ = new QCustomPlot(this);
    plot_->setNoAntialiasingOnDrag(true);
    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot_->axisRect()->setRangeZoom(Qt::Vertical);
    plot_->axisRect()->setRangeDrag(Qt::Vertical);
    plot_->xAxis->setLabel(tr("time (s)"));
    plot_->yAxis->setLabel(unit_);
    plot_->legend->setVisible(true);
    plot_->legend->setFont(font());
    plot_->legend->setBrush(QColor(255, 255, 255, 200));
    plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
    plot_->setMinimumHeight(120);
    for (const auto& s : specs_) {
        QCPGraph* g = plot_->addGraph();
        g->setName(s.label);
        // A cosmetic 1 px pen without antialiasing: the raster engine's fast path (wide or
        // antialiased lines made one replot cost ~20 ms at 100 Hz data).
        QPen pen(s.color, 1);
        pen.setCosmetic(true);
        g->setPen(pen);
        g->setAntialiased(false);
        g->setAdaptiveSampling(true);
    }
    cursor_ = new QCPItemStraightLine(plot_);
    cursor_->setPen(QPen(QColor(120, 120, 120), 1, Qt::DashLine));
    cursor_->setVisible(false);

    pause_ = new QToolButton(this);
    pause_->setText(tr("Pause"));
    pause_->setCheckable(true);
    window_ = new QComboBox(this);
    for (int s : {5, 10, 30, 60}) window_->addItem(tr("%1 s").arg(s), s);
    window_->setCurrentIndex(1);
    autoscale_ = new QCheckBox(tr("Autoscale"), this);
    autoscale_->setChecked(true);
    readout_ = new QLabel(this);
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    readout_->setMinimumWidth(120);

    auto* controls = new QHBoxLayout();
    controls->addWidget(pause_);
    controls->addWidget(window_);
    controls->addWidget(autoscale_);
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        auto* box = new QCheckBox(specs_[i].label, this);
        box->setChecked(true);
        box->setStyleSheet(QStringLiteral("QCheckBox { color: %1; font-weight: bold; }")
                               .arg(specs_[i].color.name()));
        connect(box, &QCheckBox::toggled, this, [this, i](bool on) {
            plot_->graph(int(i))->setVisible(on);
            if (on)
                plot_->graph(int(i))->addToLegend();
            else
                plot_->graph(int(i))->removeFromLegend();
        });
        enabled_.push_back(box);
        controls->addWidget(box);
    }
    controls->addWidget(readout_, 1);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(controls);
    layout->addWidget(plot_, 1);

    connect(pause_, &QToolButton::toggled, this, [this](bool paused) {
        // Paused: the time axis can be dragged and zoomed to look back.
        plot_->axisRect()->setRangeZoom(paused ? Qt::Horizontal | Qt::Vertical : Qt::Vertical);
        plot_->axisRect()->setRangeDrag(paused ? Qt::Horizontal | Qt::Vertical : Qt::Vertical);
    });
    connect(window_, &QComboBox::currentIndexChanged, this,
            [this](int) { windowS_ = window_->currentData().toDouble(); });
    connect(plot_, &QCustomPlot::afterReplot, this, [this] {
        ++replots_;
        replotMsTotal_ += plot_->replotTime(false);
    });
    connect(plot_, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
        cursorX_ = plot_->xAxis->pixelToCoord(e->position().x());
        updateReadout(cursorX_);
        if (pause_->isChecked()) plot_->replot(QCustomPlot::rpQueuedReplot);
    });
}

void PlotPanel::setPaused(bool paused) {
    pause_->setChecked(paused);
}

void PlotPanel::setWindowSeconds(double s) {
    const int i = window_->findData(int(s));
    if (i >= 0) window_->setCurrentIndex(i);
    windowS_ = s;
}

void PlotPanel::updateReadout(double x) {
    if (std::isnan(x)) return;
    cursor_->point1->setCoords(x, 0);
    cursor_->point2->setCoords(x, 1);
    cursor_->setVisible(true);
    QString text = QStringLiteral("t %1 s").arg(x, 0, 'f', 2);
    for (int i = 0; i < plot_->graphCount(); ++i) {
        QCPGraph* g = plot_->graph(i);
        if (!g->visible() || g->data()->isEmpty()) continue;
        auto it = g->data()->findBegin(x);
        if (it == g->data()->constEnd()) continue;
        text += QStringLiteral("   %1 %2").arg(g->name()).arg(it->value, 0, 'g', 4);
    }
    readout_->setText(text + QStringLiteral(" ") + unit_);
}

void PlotPanel::refresh(double now) {
    if (!isVisible() || pause_->isChecked()) return;
    const double t0 = now - windowS_;
    // One point per horizontal pixel: min/max decimation happens in the store.
    const std::size_t maxPoints = std::size_t(std::max(200, plot_->width()));
    pointsShown_ = 0;
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        QCPGraph* g = plot_->graph(int(i));
        if (!g->visible()) continue;
        scratch_.clear();
        store_.copyWindow(specs_[i].series, t0, now, maxPoints, scratch_);
        QVector<QCPGraphData> data(int(scratch_.size()));
        for (std::size_t k = 0; k < scratch_.size(); ++k)
            data[int(k)] = QCPGraphData(scratch_[k].t, scratch_[k].value * scale_);
        g->data()->set(data, true);
        pointsShown_ += int(scratch_.size());
    }
    plot_->xAxis->setRange(t0, now);
    if (autoscale_->isChecked()) {
        bool found = false;
        QCPRange range;
        for (int i = 0; i < plot_->graphCount(); ++i) {
            if (!plot_->graph(i)->visible()) continue;
            bool ok = false;
            const QCPRange r = plot_->graph(i)->getValueRange(ok);
            if (!ok) continue;
            range = found ? QCPRange(std::min(range.lower, r.lower), std::max(range.upper, r.upper))
                          : r;
            found = true;
        }
        if (found) {
            const double margin = std::max(1e-6, range.size() * 0.08);
            plot_->yAxis->setRange(range.lower - margin, range.upper + margin);
        }
    }
    if (!std::isnan(cursorX_) && cursorX_ >= t0) updateReadout(cursorX_);
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace imu::ui
