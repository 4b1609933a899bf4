// Verify: a short rotation on the calibrated stream (SCALED_IMU): the field norm should stay
// constant whatever the orientation. Pass when its spread is within the session's residual gate.
#include <QLabel>
#include <QProgressBar>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "ui/calibration_wizard_pages.hpp"

namespace imu::ui {

namespace {
constexpr std::size_t kVerifySamples = 200;
}  // namespace

VerifyPage::VerifyPage(CalibrationWizardContext& ctx, QWidget* parent)
    : QWizardPage(parent), ctx_(ctx) {
    setTitle(tr("Verify"));
    setSubTitle(
        tr("Turn the IMU once more through a few orientations: the calibrated field "
           "strength must stay the same."));
    auto* layout = new QVBoxLayout(this);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, int(kVerifySamples));
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("verifyStatus"));
    status_->setWordWrap(true);
    layout->addWidget(progress_);
    layout->addWidget(status_);
    layout->addStretch();
    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &VerifyPage::poll);
}

void VerifyPage::initializePage() {
    norms_.clear();
    headings_.clear();
    lastTime_ = -1;
    passed_ = finished_ = false;
    status_->setText(tr("Collecting SCALED_IMU..."));
    timer_->start(ctx_.pollIntervalMs);
}

void VerifyPage::cleanupPage() {
    timer_->stop();
}

void VerifyPage::poll() {
    const vehicle::VehicleSnapshot s = ctx_.vehicle->state().snapshot();
    if (s.scaledImu.received() && s.scaledImu.value.timeBootS != lastTime_) {
        lastTime_ = s.scaledImu.value.timeBootS;
        const vehicle::Vec3& m = s.scaledImu.value.mag;
        norms_.push_back(m.norm());
        headings_.push_back(std::atan2(-m.y(), m.x()));
    }
    progress_->setValue(int(norms_.size()));
    if (norms_.size() < kVerifySamples) return;
    timer_->stop();
    finished_ = true;
    const double mean = std::accumulate(norms_.begin(), norms_.end(), 0.0) / double(norms_.size());
    double var = 0;
    for (double n : norms_) var += (n - mean) * (n - mean);
    const double spread = std::sqrt(var / double(norms_.size())) / std::max(1e-9, mean);
    // Heading sweep: how much of the circle the level-heading proxy covered (45 deg bins).
    std::array<bool, 8> bins{};
    for (double h : headings_) bins[std::size_t(std::floor((h + M_PI) / (M_PI / 4))) % 8] = true;
    const int swept = int(std::count(bins.begin(), bins.end(), true)) * 45;
    const double limit = ctx_.sessionSettings.quality.maxResidualRelative;
    passed_ = spread <= limit;
    status_->setText(tr("%1: field norm %2 uT, spread %3 % (limit %4 %), heading sweep %5 deg "
                        "of 360.")
                         .arg(passed_ ? tr("PASS") : tr("FAIL"))
                         .arg(mean, 0, 'f', 2)
                         .arg(spread * 100, 0, 'f', 2)
                         .arg(limit * 100, 0, 'f', 1)
                         .arg(swept));
    status_->setStyleSheet(passed_ ? QStringLiteral("color:#207020; font-weight:bold")
                                   : QStringLiteral("color:#b03020; font-weight:bold"));
}

}  // namespace imu::ui
