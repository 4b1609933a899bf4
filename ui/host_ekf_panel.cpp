#include "ui/host_ekf_panel.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/param_table.hpp"
#include "math/units.hpp"
#include "ui/attitude_view_3d.hpp"
#include "ui/plot_panel.hpp"

namespace imu::ui {

namespace {

// Noise settings span decades (bias walk 2e-5, rate walk 2): shown with 4 significant digits,
// the arrows step by a factor of 1.25 instead of a fixed increment.
class ScaleSpinBox : public QDoubleSpinBox {
  public:
    ScaleSpinBox(double lo, double hi, QWidget* parent) : QDoubleSpinBox(parent) {
        setDecimals(12);
        setRange(lo, hi);
        setKeyboardTracking(false);
        setAccelerated(true);
    }
    QString textFromValue(double v) const override { return QLocale().toString(v, 'g', 4); }
    double valueFromText(const QString& text) const override {
        return QLocale().toDouble(text.trimmed());
    }
    QValidator::State validate(QString& text, int&) const override {
        bool ok = false;
        const double v = QLocale().toDouble(text.trimmed(), &ok);
        if (!ok) return QValidator::Intermediate;
        return v >= minimum() && v <= maximum() ? QValidator::Acceptable : QValidator::Intermediate;
    }
    void stepBy(int steps) override {
        const double v = value() > 0 ? value() : std::max(minimum(), 1e-7);
        setValue(v * std::pow(1.25, steps));
    }
};

struct NoiseDef {
    const char* label;
    const char* unit;
    fw::app::Param parameter;  // its limits are the firmware's
};

// Same order as HostEkfPanel::Noise.
const NoiseDef kNoiseDefs[] = {
    {"Gyro noise", "rad/s", fw::app::Param::EkfGyrNse},
    {"Accel noise", "m/s²", fw::app::Param::EkfAccNse},
    {"Mag noise", "µT", fw::app::Param::EkfMagNse},
    {"Rate random walk", "rad/s/√s", fw::app::Param::EkfRateRw},
    {"Gyro bias walk", "rad/s/√s", fw::app::Param::EkfBiasRw},
    {"Accel reject above", "m/s²", fw::app::Param::EkfAccRej},
};

// The float limit as the decimal it was written as (1e-2f reads 0.01, not 0.0099999998).
double decimal(float v) {
    return QString::number(double(v), 'g', 7).toDouble();
}

QString degText(double rad) {
    return QStringLiteral("%1°").arg(units::radToDeg(rad), 0, 'f', 1);
}

}  // namespace

HostEkfPanel::HostEkfPanel(vehicle::Vehicle& vehicle, AttitudeView3D* view, QWidget* parent)
    : QWidget(parent), host_(vehicle), view_(view) {
    auto* layout = new QVBoxLayout(this);
    run_ = new QCheckBox(tr("Run the host EKF (translucent board in 3D)"), this);
    layout->addWidget(run_);

    // Narrow enough for the right-hand dock column: one value per row.
    auto* readout = new QFormLayout;
    const auto value = [this] {
        auto* l = new QLabel(QStringLiteral("—"), this);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
        return l;
    };
    roll_ = value(), pitch_ = value(), yaw_ = value();
    differenceNow_ = value(), differenceRms_ = value(), differenceMax_ = value();
    auto* angles = new QHBoxLayout;
    for (QLabel* l : {roll_, pitch_, yaw_}) angles->addWidget(l);
    angles->addStretch();
    auto* spread = new QHBoxLayout;
    spread->addWidget(differenceRms_);
    spread->addWidget(new QLabel(tr("max"), this));
    spread->addWidget(differenceMax_);
    spread->addStretch();
    readout->addRow(tr("Host roll, pitch, yaw"), angles);
    readout->addRow(tr("Angle to firmware"), differenceNow_);
    readout->addRow(tr("RMS over 10 s"), spread);
    layout->addLayout(readout);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    layout->addWidget(status_);

    auto* noiseGroup = new QGroupBox(tr("EKF noise (applies at once)"), this);
    auto* form = new QFormLayout(noiseGroup);
    for (int i = 0; i < kNoiseCount; ++i) {
        const NoiseDef& d = kNoiseDefs[i];
        const fw::app::ParamDef& limits = fw::app::paramDef(d.parameter);
        auto* box = new ScaleSpinBox(decimal(limits.min), decimal(limits.max), noiseGroup);
        box->setSuffix(QStringLiteral(" ") + QString::fromUtf8(d.unit));
        box->setToolTip(tr("Firmware parameter %1").arg(QLatin1String(limits.name)));
        noise_[i] = box;
        form->addRow(tr(d.label), box);
        connect(box, &QDoubleSpinBox::valueChanged, this, [this] { applyNoise(); });
    }
    auto* buttons = new QHBoxLayout;
    resetNoise_ = new QPushButton(tr("Reset to firmware values"), noiseGroup);
    restart_ = new QPushButton(tr("Restart filter"), noiseGroup);
    buttons->addWidget(resetNoise_);
    buttons->addWidget(restart_);
    form->addRow(buttons);
    layout->addWidget(noiseGroup);

    plot_ = new PlotPanel(
        vehicle.series(), tr("deg"), units::kDegPerRad,
        {{tr("host − firmware"), hostekf::series::kHostDifference, QColor(200, 90, 20)}}, this);
    plot_->setMinimumHeight(160);
    layout->addWidget(plot_, 1);

    connect(run_, &QCheckBox::toggled, this, &HostEkfPanel::setRunning);
    connect(resetNoise_, &QPushButton::clicked, this, &HostEkfPanel::resetToFirmware);
    connect(restart_, &QPushButton::clicked, this, &HostEkfPanel::restartFilter);
    showNoise(host_.noise());
    setRunning(false);
}

void HostEkfPanel::setRunning(bool on) {
    if (run_->isChecked() != on) run_->setChecked(on);  // comes back here through toggled
    host_.setEnabled(on);
    if (view_) view_->setReferenceVisible(on);
    for (QWidget* w : {static_cast<QWidget*>(resetNoise_), static_cast<QWidget*>(restart_)})
        w->setEnabled(on);
}

bool HostEkfPanel::running() const {
    return host_.enabled();
}

void HostEkfPanel::restartFilter() {
    host_.restart();
}

void HostEkfPanel::resetToFirmware() {
    host_.useFirmwareNoise();
    showNoise(host_.noise());
}

void HostEkfPanel::applyNoise() {
    hostekf::HostEkfNoise n;
    n.gyroNoise = noise_[GyroNoise]->value();
    n.accelNoise = noise_[AccelNoise]->value();
    n.magNoise = noise_[MagNoise]->value();
    n.rateRandomWalk = noise_[RateWalk]->value();
    n.biasRandomWalk = noise_[BiasWalk]->value();
    n.accelRejectThreshold = noise_[AccelReject]->value();
    host_.setNoise(n);
}

void HostEkfPanel::showNoise(const hostekf::HostEkfNoise& n) {
    const double values[kNoiseCount] = {n.gyroNoise,      n.accelNoise,     n.magNoise,
                                        n.rateRandomWalk, n.biasRandomWalk, n.accelRejectThreshold};
    for (int i = 0; i < kNoiseCount; ++i) {
        const QSignalBlocker block(noise_[i]);
        noise_[i]->setValue(values[i]);
    }
}

void HostEkfPanel::refresh(double now) {
    if (!host_.enabled()) return;
    host_.update();
    const hostekf::HostEstimatorStatus& s = host_.status();
    // Until the user changes them, the spin boxes follow the firmware's EKF_* values.
    if (!s.noiseOverridden) showNoise(host_.noise());
    if (!isVisible()) {
        if (view_ && s.attitude) view_->setReferenceAttitude(*s.attitude);
        return;
    }
    if (s.attitude) {
        roll_->setText(degText(s.euler.roll));
        pitch_->setText(degText(s.euler.pitch));
        yaw_->setText(degText(s.euler.yaw));
        if (view_) view_->setReferenceAttitude(*s.attitude);
    }
    const QString dash = QStringLiteral("—");
    differenceNow_->setText(s.differenceDeg ? QStringLiteral("%1°").arg(*s.differenceDeg, 0, 'f', 3)
                                            : dash);
    differenceRms_->setText(s.compared ? QStringLiteral("%1°").arg(s.differenceRmsDeg, 0, 'f', 3)
                                       : dash);
    differenceMax_->setText(s.compared ? QStringLiteral("%1°").arg(s.differenceMaxDeg, 0, 'f', 3)
                                       : dash);
    status_->setText(
        tr("%1 RAW_IMU, %2 lost, %3 gaps, %4 restarts; %5; %6")
            .arg(s.samples)
            .arg(s.lost)
            .arg(s.ekf.gaps)
            .arg(s.restarts + s.ekf.timeResets)
            .arg(s.firmwareParameters ? tr("firmware parameters")
                                      : tr("firmware defaults (parameters not received)"))
            .arg(s.noiseOverridden ? tr("your noise settings") : tr("firmware noise settings")));
    plot_->refresh(now);
}

QString HostEkfPanel::differenceText() const {
    return differenceNow_->text();
}

QString HostEkfPanel::hostText() const {
    return QStringLiteral("%1 %2 %3").arg(roll_->text(), pitch_->text(), yaw_->text());
}

}  // namespace imu::ui
