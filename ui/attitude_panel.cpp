#include "ui/attitude_panel.hpp"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "math/units.hpp"
#include "ui/artificial_horizon.hpp"
#include "ui/heading_indicator.hpp"
#include "ui/live_label.hpp"

namespace imu::ui {
namespace {

// Rates, quaternion and age are read, not watched: 10 times a second is plenty.
constexpr double kDetailIntervalS = 0.1;
const QColor kAlarm(0xd3, 0x33, 0x33);
const QColor kStale(0x90, 0x90, 0x90);

LiveLabel* bigValue(QWidget* parent) {
    auto* l = new LiveLabel(QStringLiteral("-179.9°"), parent);
    QFont f = l->font();
    f.setPointSizeF(f.pointSizeF() * 1.6);
    f.setBold(true);
    f.setStyleHint(QFont::Monospace);
    f.setFamily(QStringLiteral("DejaVu Sans Mono"));
    l->setFont(f);
    l->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    l->setText(QStringLiteral("--"));
    return l;
}

double wrap360(double deg) {
    deg = std::fmod(deg, 360.0);
    return deg < 0 ? deg + 360 : deg;
}

}  // namespace

DeclinationChoice chooseDeclination(std::optional<double> magDecDeg,
                                    std::optional<double> wmmAtFixRad) {
    if (magDecDeg && *magDecDeg != 0)
        return {units::degToRad(*magDecDeg), AttitudePanel::tr("MAG_DEC parameter")};
    if (wmmAtFixRad)
        return {*wmmAtFixRad, magDecDeg
                                  ? AttitudePanel::tr("WMM at the GPS fix; MAG_DEC is 0, unset")
                                  : AttitudePanel::tr("WMM at the GPS fix")};
    if (magDecDeg) return {0.0, AttitudePanel::tr("MAG_DEC parameter, no GPS fix")};
    return {std::nan(""), QString()};
}

AttitudePanel::AttitudePanel(QWidget* parent) : QWidget(parent) {
    horizon_ = new ArtificialHorizon(this);
    heading_ = new HeadingIndicator(this);
    roll_ = bigValue(this);
    pitch_ = bigValue(this);
    yaw_ = bigValue(this);
    trueHeading_ = bigValue(this);
    declination_ =
        new LiveLabel(tr("Declination -12.34° (WMM at the GPS fix; MAG_DEC is 0)"), this);
    rates_ = new LiveLabel(tr("Rates  p -999.9  q -999.9  r -999.9 °/s"), this);
    quaternion_ = new LiveLabel(tr("q  [-0.0000  -0.0000  -0.0000  -0.0000]"), this);
    age_ = new LiveLabel(tr("Attitude stale: 999.9 s old"), this);

    auto* numbers = new QGridLayout();
    int row = 0;
    const auto addRow = [&](const QString& name, LiveLabel* value) {
        auto* n = new QLabel(name, this);
        numbers->addWidget(n, row, 0);
        numbers->addWidget(value, row, 1);
        ++row;
    };
    addRow(tr("Roll"), roll_);
    addRow(tr("Pitch"), pitch_);
    addRow(tr("Yaw (magnetic)"), yaw_);
    addRow(tr("True heading"), trueHeading_);
    numbers->addWidget(declination_, row++, 0, 1, 2);
    numbers->addWidget(rates_, row++, 0, 1, 2);
    numbers->addWidget(quaternion_, row++, 0, 1, 2);
    numbers->addWidget(age_, row++, 0, 1, 2);
    numbers->setRowStretch(row, 1);

    auto* instruments = new QHBoxLayout();
    instruments->addWidget(horizon_);
    instruments->addWidget(heading_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(instruments, 3);
    layout->addLayout(numbers, 2);
}

QString AttitudePanel::rollText() const {
    return roll_->text();
}

QString AttitudePanel::ageText() const {
    return age_->text();
}

QColor AttitudePanel::rollColor() const {
    return roll_->color();
}

QString AttitudePanel::declinationText() const {
    return declination_->text();
}

void AttitudePanel::refresh(const vehicle::VehicleSnapshot& s, double now, double declinationRad,
                            const QString& declinationSource) {
    const AttitudeStatus status = attitudeStatus(s.attitude, now);
    horizon_->setStatus(status);
    heading_->setStatus(status);
    status_ = status;
    if (status.freshness == AttitudeFreshness::None) {
        // Nothing received: no number at all, rather than a level attitude that never came.
        for (LiveLabel* l : {roll_, pitch_, yaw_, trueHeading_}) l->setText(QStringLiteral("--"));
        rates_->setText(QString());
        quaternion_->setText(QString());
        age_->setText(tr("No attitude received yet."), kAlarm);
        detailsAt_ = -1e9;
        return;
    }
    const QColor valueColor = status.freshness == AttitudeFreshness::Stale ? kStale : QColor();
    const auto& a = s.attitude.value;
    const bool knownDeclination = !std::isnan(declinationRad);
    const double trueHeading = a.euler.yaw + (knownDeclination ? declinationRad : 0);
    displayed_ = {units::radToDeg(a.euler.roll), units::radToDeg(a.euler.pitch),
                  wrap360(units::radToDeg(a.euler.yaw)), wrap360(units::radToDeg(trueHeading)),
                  a.timeBootS};
    roll_->setText(QString::asprintf("%+.1f°", displayed_.rollDeg), valueColor);
    pitch_->setText(QString::asprintf("%+.1f°", displayed_.pitchDeg), valueColor);
    yaw_->setText(QString::asprintf("%.1f°", displayed_.yawDeg), valueColor);
    trueHeading_->setText(
        knownDeclination ? QString::asprintf("%.1f°", displayed_.trueHeadingDeg) : tr("unknown"),
        valueColor);
    horizon_->setAttitude(a.euler.roll, a.euler.pitch);
    heading_->setHeading(trueHeading, declinationRad);
    // Throttled, but a change between live and stale shows at once.
    if (std::abs(now - detailsAt_) < kDetailIntervalS && status.freshness == detailsFreshness_)
        return;
    detailsAt_ = now;
    detailsFreshness_ = status.freshness;
    declination_->setText(knownDeclination
                              ? tr("Declination %1° (%2)")
                                    .arg(units::radToDeg(declinationRad), 0, 'f', 2)
                                    .arg(declinationSource)
                              : tr("Declination unknown: no MAG_DEC parameter and no GPS fix"));
    rates_->setText(tr("Rates  p %1  q %2  r %3 °/s")
                        .arg(units::radToDeg(a.bodyRate[0]), 6, 'f', 1)
                        .arg(units::radToDeg(a.bodyRate[1]), 6, 'f', 1)
                        .arg(units::radToDeg(a.bodyRate[2]), 6, 'f', 1),
                    valueColor);
    quaternion_->setText(tr("q  [%1  %2  %3  %4]")
                             .arg(a.q[0], 0, 'f', 4)
                             .arg(a.q[1], 0, 'f', 4)
                             .arg(a.q[2], 0, 'f', 4)
                             .arg(a.q[3], 0, 'f', 4),
                         valueColor);
    const double age = s.attitude.age(now);
    if (status.freshness == AttitudeFreshness::Stale)
        age_->setText(tr("Attitude stale: %1 (%2 s old)").arg(status.text).arg(age, 0, 'f', 1),
                      kAlarm);
    else
        age_->setText(tr("Attitude age %1 ms").arg(age * 1000, 0, 'f', 0));
}

}  // namespace imu::ui
