// Collect: every RAW_IMU into the live session, read from the vehicle's tap at each timer tick
// (none is skipped between ticks; a reader that falls behind the ring is told how many it lost).
// The bars, loci, coverage, hint and warnings follow the session's status. Nothing is sent to
// the device here.
#include <qcustomplot.h>
#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

#include "ui/calibration_wizard_pages.hpp"
#include "ui/calibration_wizard_widgets.hpp"
#include "vehicle/clock.hpp"

namespace imu::ui {

namespace {
constexpr double kRateWindowS = 1.0;
const char* const kPlaneNames[3] = {"XY", "YZ", "ZX"};
const int kPlaneAxes[3][2] = {{0, 1}, {1, 2}, {2, 0}};
}  // namespace

CollectPage::CollectPage(CalibrationWizardContext& ctx, QWidget* parent)
    : QWizardPage(parent), ctx_(ctx) {
    setTitle(tr("Collect"));
    setSubTitle(tr("Turn the IMU slowly through full rounds in every orientation."));
    auto* layout = new QVBoxLayout(this);
    auto* top = new QGridLayout;
    const char* axisNames[3] = {"X", "Y", "Z"};
    for (int a = 0; a < 3; ++a) {
        bars_[std::size_t(a)] = new AxisRangeBar(QLatin1String(axisNames[a]) + tr(" uT"), this);
        top->addWidget(bars_[std::size_t(a)], a, 0);
    }
    coverage_ = new CoverageView(this);
    top->addWidget(coverage_, 0, 1, 3, 1);
    layout->addLayout(top);

    auto* plots = new QGridLayout;
    for (int i = 0; i < 3; ++i) {
        auto* plot = new QCustomPlot(this);
        plot->setObjectName(QStringLiteral("locus%1").arg(QLatin1String(kPlaneNames[i])));
        plot->setMinimumSize(180, 180);
        plot->addGraph();
        plot->graph(0)->setLineStyle(QCPGraph::lsNone);
        plot->graph(0)->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 3));
        plot->graph(0)->setPen(QPen(QColor(40, 100, 200)));
        auto* fit = new QCPCurve(plot->xAxis, plot->yAxis);
        fit->setPen(QPen(QColor(220, 60, 40), 1.5));
        plot->xAxis->setLabel(QString(QChar(kPlaneNames[i][0])) + tr(" uT"));
        plot->yAxis->setLabel(QString(QChar(kPlaneNames[i][1])) + tr(" uT"));
        plots->addWidget(plot, 0, i);
        loci_[std::size_t(i)] = plot;
    }
    layout->addLayout(plots, 1);

    coverageLabel_ = new QLabel(this);
    hint_ = new QLabel(this);
    hint_->setObjectName(QStringLiteral("hint"));
    hint_->setWordWrap(true);
    blocker_ = new QLabel(this);
    blocker_->setObjectName(QStringLiteral("blocker"));
    blocker_->setWordWrap(true);
    counts_ = new QLabel(this);
    warnings_ = new QLabel(this);
    warnings_->setWordWrap(true);
    warnings_->setStyleSheet(QStringLiteral("color:#b05000"));
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 100);
    layout->addWidget(coverageLabel_);
    layout->addWidget(hint_);
    layout->addWidget(blocker_);
    layout->addWidget(counts_);
    layout->addWidget(warnings_);
    layout->addWidget(progress_);

    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &CollectPage::poll);
}

void CollectPage::initializePage() {
    calibration::LiveSessionSettings settings = ctx_.sessionSettings;
    settings.expected = ctx_.wmm;
    ctx_.session = std::make_unique<calibration::LiveCalibrationSession>(settings);
    ctx_.report.reset();
    rateWindowStart_ = vehicle::monotonicSeconds();
    feed_.start(ctx_.vehicle->rawImuTap(), rateWindowStart_);
    rateWindowCount_ = 0;
    arrivalRateHz_ = 0;
    plotted_ = 0;
    for (QCustomPlot* p : loci_) p->graph(0)->data()->clear();
    refresh();
    timer_->start(ctx_.pollIntervalMs);
}

void CollectPage::cleanupPage() {
    stopCollecting();
}

void CollectPage::stopCollecting() {
    timer_->stop();
}

double CollectPage::progress() const {
    return ctx_.session ? ctx_.session->progress() : 0;
}

void CollectPage::poll() {
    if (!ctx_.session) return;
    const double now = vehicle::monotonicSeconds();
    const bool wasComplete = isComplete();
    rateWindowCount_ += feed_.pump(ctx_.vehicle->rawImuTap(), *ctx_.session, now);
    if (now - rateWindowStart_ >= kRateWindowS) {
        arrivalRateHz_ = double(rateWindowCount_) / (now - rateWindowStart_);
        rateWindowStart_ = now;
        rateWindowCount_ = 0;
    }
    refresh();
    if (wasComplete != isComplete()) emit completeChanged();
}

bool CollectPage::linkPaused() const {
    return ctx_.session && ctx_.session->paused();
}

QString CollectPage::hintText() const {
    return hint_->text();
}

QString CollectPage::countsText() const {
    return counts_->text();
}

void CollectPage::refresh() {
    if (!ctx_.session) return;
    const calibration::LiveStatus st = ctx_.session->status();
    double fullScale = 10;
    for (const auto& a : st.axes)
        if (a.min <= a.max) fullScale = std::max({fullScale, std::abs(a.min), std::abs(a.max)});
    fullScale *= 1.1;
    for (std::size_t a = 0; a < 3; ++a)
        bars_[a]->setRange(st.axes[a].min, st.axes[a].max, st.axes[a].current, fullScale);

    const auto& samples = ctx_.session->samples();
    for (int i = 0; i < 3; ++i) {
        QCustomPlot* plot = loci_[std::size_t(i)];
        const int u = kPlaneAxes[i][0], v = kPlaneAxes[i][1];
        for (std::size_t k = plotted_; k < samples.mag.size(); ++k) {
            if (!samples.magValid.empty() && !samples.magValid[k]) continue;
            plot->graph(0)->addData(samples.mag[k][u], samples.mag[k][v]);
        }
        // The paper's fit seen in this plane: centre B' = (max+min)/2, half-ranges as axes.
        auto* fit = qobject_cast<QCPCurve*>(plot->plottable(1));
        if (fit && st.axes[std::size_t(u)].min < st.axes[std::size_t(u)].max &&
            st.axes[std::size_t(v)].min < st.axes[std::size_t(v)].max) {
            const auto& au = st.axes[std::size_t(u)];
            const auto& av = st.axes[std::size_t(v)];
            QVector<double> t, x, y;
            for (int k = 0; k <= 72; ++k) {
                const double ang = k * 2 * M_PI / 72;
                t << k;
                x << (au.max + au.min) / 2 + (au.max - au.min) / 2 * std::cos(ang);
                y << (av.max + av.min) / 2 + (av.max - av.min) / 2 * std::sin(ang);
            }
            fit->setData(t, x, y);
        }
        plot->xAxis->setRange(-fullScale, fullScale);
        plot->yAxis->setRange(-fullScale, fullScale);
        plot->replot(QCustomPlot::rpQueuedReplot);
    }
    plotted_ = samples.mag.size();

    coverage_->setCells(ctx_.session->cells(), ctx_.session->samplesPerCell());
    coverageLabel_->setText(tr("Coverage: %1 of %2 directions (%3 %)")
                                .arg(st.coveredCells)
                                .arg(st.cellCount)
                                .arg(st.coveredFraction * 100, 0, 'f', 0));
    hint_->setText(st.paused ? tr("<b>Link lost \u2014 paused.</b> No RAW_IMU for over %1 s; "
                                  "collection resumes on reconnect, nothing collected is lost.")
                                   .arg(vehicle::CalibrationFeed::kStaleAfterS, 0, 'f', 0)
                             : tr("<b>Next:</b> ") + QString::fromStdString(st.hint));
    hint_->setToolTip(QString::fromStdString(st.hintDetail));
    counts_->setText(tr("Samples: %1 received, %2 accepted, %3 spikes, %4 overflow, %5 lost; "
                        "%6 Hz arriving (%7 Hz device clock)")
                         .arg(st.received)
                         .arg(st.accepted)
                         .arg(st.spikes)
                         .arg(st.overflow)
                         .arg(feed_.lost())
                         .arg(arrivalRateHz_, 0, 'f', 1)
                         .arg(st.rateHz, 0, 'f', 1));
    counts_->setStyleSheet(feed_.lost() > 0 ? QStringLiteral("color:#b05000") : QString());
    blocker_->setText(st.progress >= 100 ? QString() : tr("Not complete yet: ") + blockerText(st));
    QStringList w;
    for (const auto& x : st.warnings) w << QString::fromStdString(x.text);
    warnings_->setText(w.join(QStringLiteral("\n")));
    progress_->setValue(int(std::floor(st.progress)));
}

// Why progress is not at 100 yet, named like the final verdict would name it.
QString CollectPage::blockerText(const calibration::LiveStatus& st) const {
    if (st.paused) return tr("the link is down.");
    const calibration::LiveBlocker b = ctx_.session->blocker(st);
    if (!b.verdict) return QString::fromStdString(b.why);
    return QStringLiteral("<b>%1</b> \u2014 %2")
        .arg(QLatin1String(calibration::toString(*b.verdict)), QString::fromStdString(b.why));
}

QString CollectPage::blockerText() const {
    return blocker_->text();
}

bool CollectPage::isComplete() const {
    return ctx_.session && ctx_.session->progress() >= 100;
}

bool CollectPage::validatePage() {
    stopCollecting();
    ctx_.report = ctx_.session->finish();
    ctx_.reportSamples = ctx_.session->samples();
    return true;
}

}  // namespace imu::ui
