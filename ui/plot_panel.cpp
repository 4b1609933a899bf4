#include "ui/plot_panel.hpp"

#include <qcustomplot.h>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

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
    plot_->xAxis->setLabel(tr("time (s, 0 = now)"));
    plot_->yAxis->setLabel(unit_);
    // No legend in the plot: the series check boxes above it, in the curves' colours, are the
    // legend (text drawn in every frame's curve layer cost about 0.25 ms a plot).
    plot_->legend->setVisible(false);
    plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
    plot_->setMinimumHeight(120);
    // Two paint buffers, composited on every repaint: everything that changes only with the
    // axes, and the curves (with the cursor) on top, redrawn alone each frame.
    // QCustomPlot's own "overlay" layer would be a third buffer.
    plot_->layer(QStringLiteral("overlay"))->setMode(QCPLayer::lmLogical);
    plot_->addLayer(QStringLiteral("curves"), plot_->layer(QStringLiteral("overlay")),
                    QCustomPlot::limAbove);
    curves_ = plot_->layer(QStringLiteral("curves"));
    curves_->setMode(QCPLayer::lmBuffered);
    // It paints every pixel: the dock and panel below need no repaint when it changes.
    plot_->setAttribute(Qt::WA_OpaquePaintEvent);
    plot_->xAxis->setRange(-windowS_, 0);
    for (const auto& s : specs_) {
        QCPGraph* g = plot_->addGraph();
        g->setLayer(curves_);
        g->setName(s.label);
        // A cosmetic 1 px pen without antialiasing: the raster engine's fast path
        // (wide or antialiased lines made one replot cost ~20 ms at 100 Hz data).
        QPen pen(s.color, 1);
        pen.setCosmetic(true);
        g->setPen(pen);
        g->setAntialiased(false);
        g->setAdaptiveSampling(true);
    }
    cursor_ = new QCPItemStraightLine(plot_);
    cursor_->setLayer(curves_);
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
        box->setToolTip(tr("Show or hide %1").arg(specs_[i].label));
        connect(box, &QCheckBox::toggled, this, [this, i](bool on) {
            fullReplotPending_ = true;  // the autoscaled range may change
            plot_->graph(int(i))->setVisible(on);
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
        ++fullReplots_;
        replotMsTotal_ += plot_->replotTime(false);
    });
    connect(plot_, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
        cursorAgo_ = plot_->xAxis->pixelToCoord(e->position().x());
        updateReadout(cursorAgo_);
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
    readoutText_ = QStringLiteral("t %1 s").arg(x, 0, 'f', 2);
    for (int i = 0; i < plot_->graphCount(); ++i) {
        QCPGraph* g = plot_->graph(i);
        if (!g->visible() || g->data()->isEmpty()) continue;
        auto it = g->data()->findBegin(x);
        if (it == g->data()->constEnd()) continue;
        readoutText_ += QStringLiteral("   %1 %2").arg(g->name()).arg(it->value, 0, 'g', 4);
    }
    readoutText_ += QLatin1Char(' ');
    readoutText_ += unit_;
    readout_->setText(readoutText_);
}

bool PlotPanel::autoscaleRange(double& lower, double& upper) const {
    if (!(dataLower_ <= dataUpper_)) return false;  // nothing shown
    const QCPRange data(dataLower_, dataUpper_);
    const QCPRange shown = plot_->yAxis->range();
    const double span = std::max(1e-6, data.size());
    // Keep the range while the data fit inside it and use at least half of it:
    // the axes (and their labels) are then not redrawn every frame.
    if (data.lower >= shown.lower && data.upper <= shown.upper && span >= 0.5 * shown.size())
        return false;
    lower = data.lower - 0.15 * span;
    upper = data.upper + 0.15 * span;
    return true;
}

void PlotPanel::refresh(double now) {
    if (!isVisible() || pause_->isChecked()) return;
    const double t0 = now - windowS_;
    // One point per horizontal pixel: min/max decimation happens in the store.
    const std::size_t maxPoints = std::size_t(std::max(200, plot_->width()));
    pointsShown_ = 0;
    // The value range of what is shown, for autoscale (instead of a second pass over the graphs).
    dataLower_ = std::numeric_limits<double>::infinity();
    dataUpper_ = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        QCPGraph* g = plot_->graph(int(i));
        if (!g->visible()) continue;
        scratch_.clear();
        store_.copyWindow(specs_[i].series, t0, now, maxPoints, scratch_);
        // Refilled in place: the container keeps its capacity from frame to frame, and the points
        // come in time order, so each add is an append.
        QCPGraphDataContainer& data = *g->data();
        data.clear();
        for (const vehicle::SeriesPoint& p : scratch_) {
            const double v = p.value * scale_;
            data.add(QCPGraphData(p.t - now, v));  // a NaN is a gap in the curve
            if (std::isnan(v)) continue;
            dataLower_ = std::min(dataLower_, v);
            dataUpper_ = std::max(dataUpper_, v);
        }
        pointsShown_ += int(scratch_.size());
    }
    bool full = fullReplotPending_;
    if (plot_->xAxis->range() != QCPRange(-windowS_, 0)) {
        plot_->xAxis->setRange(-windowS_, 0);
        full = true;
    }
    double lower = 0, upper = 0;
    if (autoscale_->isChecked() && autoscaleRange(lower, upper)) {
        plot_->yAxis->setRange(lower, upper);
        full = true;
    }
    if (!std::isnan(cursorAgo_) && cursorAgo_ >= -windowS_) updateReadout(cursorAgo_);
    if (full) {
        fullReplotPending_ = false;
        plot_->replot(QCustomPlot::rpQueuedReplot);
        return;
    }
    // Only the curves (and the cursor) changed: redraw their layer's buffer. (It
    // falls back to a full replot by itself when the buffers were invalidated,
    // e.g. by a resize.)
    QElapsedTimer timer;
    timer.start();
    const unsigned long fullBefore = fullReplots_;
    curves_->replot();
    if (fullReplots_ == fullBefore) {
        ++replots_;
        replotMsTotal_ += timer.nsecsElapsed() * 1e-6;
    }
}

}  // namespace imu::ui
