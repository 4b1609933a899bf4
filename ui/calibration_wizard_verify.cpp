// Verify: a short rotation on the calibrated stream (every SCALED_IMU, from the vehicle's tap):
// the field norm should stay constant whatever the orientation. Pass when its spread is within
// the session's residual gate. A dropped link pauses the check until samples flow again.
#include <qcustomplot.h>

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "ui/calibration_wizard_pages.hpp"
#include "vehicle/clock.hpp"

namespace imu::ui {

namespace {
constexpr std::size_t kVerifySamples = 200;  // at least this many SCALED_IMU
constexpr int kWantedSweepDeg = 270;         // and this much of the heading circle,
constexpr double kMaxSpanS = 20.0;           // or this long on the device clock
constexpr double kStaleS = 1.0;

constexpr int kHeadingBins = 8;  // 45 deg each

std::size_t headingBin(double headingRad) {
    return std::size_t(std::floor((headingRad + M_PI) / (2 * M_PI / kHeadingBins))) % kHeadingBins;
}

// How much of the circle the level-heading proxy covered (45 deg bins).
int sweptDegrees(const std::vector<double>& headings) {
    std::array<bool, kHeadingBins> bins{};
    for (double h : headings) bins[headingBin(h)] = true;
    return int(std::count(bins.begin(), bins.end(), true)) * (360 / kHeadingBins);
}

QCustomPlot* smallPlot(QWidget* parent, const QString& x, const QString& y) {
    auto* plot = new QCustomPlot(parent);
    plot->setMinimumHeight(220);
    plot->xAxis->setLabel(x);
    plot->yAxis->setLabel(y);
    plot->setNotAntialiasedElements(QCP::aeAll);
    return plot;
}
}  // namespace

VerifyPage::VerifyPage(CalibrationWizardContext& ctx, QWidget* parent)
    : QWizardPage(parent), ctx_(ctx) {
    setTitle(tr("Verify"));
    setSubTitle(
        tr("Turn the IMU once more through a few orientations: the calibrated field "
           "strength must stay the same. Finish keeps the new calibration, Cancel puts the "
           "previous one back."));
    auto* layout = new QVBoxLayout(this);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 100);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("verifyStatus"));
    status_->setWordWrap(true);
    layout->addWidget(progress_);
    layout->addWidget(status_);

    // What the verdict is made of: the calibrated field strength over the rotation with the
    // allowed band, and which heading sectors the turn went through.
    normPlot_ = smallPlot(this, tr("device time (s)"), tr("|m| (uT)"));
    normPlot_->setObjectName(QStringLiteral("verifyNormPlot"));
    normPlot_->addGraph();
    normPlot_->graph(0)->setPen(QPen(QColor(30, 90, 200)));
    normPlot_->graph(0)->setName(tr("calibrated field strength"));
    for (int i = 0; i < 2; ++i) {
        normPlot_->addGraph();
        normPlot_->graph(i + 1)->setPen(QPen(QColor(200, 60, 40), 1, Qt::DashLine));
    }
    normPlot_->graph(1)->setName(tr("mean ± RMS-spread limit"));
    normPlot_->legend->setVisible(true);
    normPlot_->legend->removeItem(2);
    sweepPlot_ = smallPlot(this, tr("heading (deg, level proxy)"), tr("samples"));
    sweepPlot_->setObjectName(QStringLiteral("verifySweepPlot"));
    sweepBars_ = new QCPBars(sweepPlot_->xAxis, sweepPlot_->yAxis);
    sweepBars_->setWidth(360.0 / kHeadingBins * 0.9);
    sweepBars_->setBrush(QColor(60, 150, 80));
    sweepBars_->setPen(Qt::NoPen);
    sweepPlot_->xAxis->setRange(-180, 180);
    auto* plots = new QHBoxLayout;
    plots->addWidget(normPlot_, 3);
    plots->addWidget(sweepPlot_, 2);
    layout->addLayout(plots);
    layout->addStretch();
    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &VerifyPage::poll);
}

void VerifyPage::initializePage() {
    norms_.clear();
    headings_.clear();
    times_.clear();
    for (int i = 0; i < normPlot_->graphCount(); ++i) normPlot_->graph(i)->data()->clear();
    sweepBars_->data()->clear();
    normPlot_->replot();
    sweepPlot_->replot();
    cursor_ = ctx_.vehicle->scaledImuTap().cursorAtEnd();
    lost_ = 0;
    lastArrival_ = vehicle::monotonicSeconds();
    paused_ = false;
    passed_ = finished_ = false;
    status_->setStyleSheet(QString());
    status_->setText(tr("Collecting SCALED_IMU..."));
    timer_->start(ctx_.pollIntervalMs);
}

void VerifyPage::cleanupPage() {
    stopChecking();
}

void VerifyPage::stopChecking() {
    timer_->stop();
}

QString VerifyPage::statusText() const {
    return status_->text();
}

void VerifyPage::poll() {
    batch_.clear();
    lost_ += ctx_.vehicle->scaledImuTap().readSince(cursor_, batch_);
    for (const auto& r : batch_) {
        if (norms_.empty()) firstTime_ = r.value.timeBootS;
        lastTime_ = r.value.timeBootS;
        const vehicle::Vec3& m = r.value.mag;
        norms_.push_back(m.norm());
        headings_.push_back(std::atan2(-m.y(), m.x()));
        times_.push_back(lastTime_ - firstTime_);
    }
    if (!batch_.empty()) showPlots();
    const double now = vehicle::monotonicSeconds();
    if (!batch_.empty()) lastArrival_ = batch_.back().now;
    paused_ = batch_.empty() && now - lastArrival_ > kStaleS;
    const int swept = sweptDegrees(headings_);
    const double span = norms_.empty() ? 0 : lastTime_ - firstTime_;
    const double sampleShare = std::min(1.0, double(norms_.size()) / double(kVerifySamples));
    const double turnShare =
        std::max(std::min(1.0, double(swept) / kWantedSweepDeg), std::min(1.0, span / kMaxSpanS));
    progress_->setValue(int(100 * std::min(sampleShare, turnShare)));
    if (sampleShare < 1 || turnShare < 1) {
        status_->setText(paused_ ? tr("<b>Link lost \u2014 paused.</b> The check resumes on "
                                      "reconnect (%1 samples so far).")
                                       .arg(norms_.size())
                                 : tr("Collecting SCALED_IMU: %1 samples, %2 lost; heading "
                                      "turned through %3 of %4 deg.")
                                       .arg(norms_.size())
                                       .arg(lost_)
                                       .arg(swept)
                                       .arg(kWantedSweepDeg));
        return;
    }
    timer_->stop();
    judge();
}

void VerifyPage::showPlots() {
    if (norms_.empty()) return;
    const QVector<double> t(times_.begin(), times_.end());
    const QVector<double> n(norms_.begin(), norms_.end());
    normPlot_->graph(0)->setData(t, n, true);
    const double mean = std::accumulate(norms_.begin(), norms_.end(), 0.0) / double(norms_.size());
    const double limit = ctx_.sessionSettings.quality.maxResidualRelative;
    const QVector<double> ends{0.0, t.back()};
    normPlot_->graph(1)->setData(ends, {mean * (1 + limit), mean * (1 + limit)}, true);
    normPlot_->graph(2)->setData(ends, {mean * (1 - limit), mean * (1 - limit)}, true);
    normPlot_->xAxis->setRange(0, std::max(1.0, t.back()));
    normPlot_->yAxis->setRange(mean * (1 - 3 * limit), mean * (1 + 3 * limit));
    normPlot_->replot(QCustomPlot::rpQueuedReplot);

    std::array<double, kHeadingBins> counts{};
    for (double h : headings_) counts[headingBin(h)] += 1;
    QVector<double> centres, values;
    for (int i = 0; i < kHeadingBins; ++i) {
        centres.push_back(-180.0 + (i + 0.5) * 360.0 / kHeadingBins);
        values.push_back(counts[std::size_t(i)]);
    }
    sweepBars_->setData(centres, values, true);
    sweepPlot_->yAxis->setRange(0, std::max(1.0, *std::max_element(values.begin(), values.end())));
    sweepPlot_->replot(QCustomPlot::rpQueuedReplot);
}

void VerifyPage::judge() {
    finished_ = true;
    const double mean = std::accumulate(norms_.begin(), norms_.end(), 0.0) / double(norms_.size());
    double var = 0;
    for (double n : norms_) var += (n - mean) * (n - mean);
    const double spread = std::sqrt(var / double(norms_.size())) / std::max(1e-9, mean);
    const int swept = sweptDegrees(headings_);
    const double limit = ctx_.sessionSettings.quality.maxResidualRelative;
    passed_ = spread <= limit;
    status_->setText(tr("%1: field norm %2 uT, spread %3 % (limit %4 %), heading sweep %5 deg "
                        "of 360; %6 samples over %7 s, %8 lost.")
                         .arg(passed_ ? tr("PASS") : tr("FAIL"))
                         .arg(mean, 0, 'f', 2)
                         .arg(spread * 100, 0, 'f', 2)
                         .arg(limit * 100, 0, 'f', 1)
                         .arg(swept)
                         .arg(norms_.size())
                         .arg(lastTime_ - firstTime_, 0, 'f', 1)
                         .arg(lost_));
    status_->setStyleSheet(passed_ ? QStringLiteral("color:#207020; font-weight:bold")
                                   : QStringLiteral("color:#b03020; font-weight:bold"));
}

}  // namespace imu::ui
