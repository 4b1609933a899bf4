#include "ui/attitude_panel.hpp"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/artificial_horizon.hpp"
#include "ui/heading_indicator.hpp"

namespace imu::ui {
namespace {

constexpr double kDeg = 180.0 / M_PI;
// Rates, quaternion and age are read, not watched: 10 times a second is plenty (each change of a
// word-wrapped label costs a text layout of the panel).
constexpr double kDetailIntervalS = 0.1;

QLabel* bigValue(QWidget* parent) {
    auto* l = new QLabel(QStringLiteral("--"), parent);
    QFont f = l->font();
    f.setPointSizeF(f.pointSizeF() * 1.6);
    f.setBold(true);
    f.setStyleHint(QFont::Monospace);
    f.setFamily(QStringLiteral("DejaVu Sans Mono"));
    l->setFont(f);
    l->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    // A fixed size: a new number every frame then only repaints the label; a label whose size
    // may change makes every setText() lay the whole panel out again.
    const QFontMetrics m = l->fontMetrics();
    l->setFixedSize(std::max(m.horizontalAdvance(QStringLiteral("-179.9°")),
                             m.horizontalAdvance(AttitudePanel::tr("unknown"))) +
                        8,
                    l->sizeHint().height());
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
        return {*magDecDeg / kDeg, AttitudePanel::tr("MAG_DEC parameter")};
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
    declination_ = new QLabel(this);
    rates_ = new QLabel(this);
    quaternion_ = new QLabel(this);
    age_ = new QLabel(this);
    for (QLabel* l : {declination_, rates_, quaternion_, age_}) {
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
        l->setWordWrap(true);
    }

    auto* numbers = new QGridLayout();
    int row = 0;
    const auto addRow = [&](const QString& name, QLabel* value) {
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

QString AttitudePanel::declinationText() const {
    return declination_->text();
}

void AttitudePanel::refresh(const vehicle::VehicleSnapshot& s, double now, double declinationRad,
                            const QString& declinationSource) {
    if (!s.attitude.received()) {
        age_->setText(tr("No attitude received yet."));
        detailsAt_ = -1e9;
        return;
    }
    const auto& a = s.attitude.value;
    const bool knownDeclination = !std::isnan(declinationRad);
    const double trueHeading = a.euler.yaw + (knownDeclination ? declinationRad : 0);
    displayed_ = {a.euler.roll * kDeg, a.euler.pitch * kDeg, wrap360(a.euler.yaw * kDeg),
                  wrap360(trueHeading * kDeg), a.timeBootS};
    roll_->setText(QString::asprintf("%+.1f°", displayed_.rollDeg));
    pitch_->setText(QString::asprintf("%+.1f°", displayed_.pitchDeg));
    yaw_->setText(QString::asprintf("%.1f°", displayed_.yawDeg));
    trueHeading_->setText(knownDeclination ? QString::asprintf("%.1f°", displayed_.trueHeadingDeg)
                                           : tr("unknown"));
    horizon_->setAttitude(a.euler.roll, a.euler.pitch);
    heading_->setHeading(trueHeading, declinationRad);
    if (std::abs(now - detailsAt_) < kDetailIntervalS) return;
    detailsAt_ = now;
    declination_->setText(knownDeclination
                              ? tr("Declination %1° (%2)")
                                    .arg(declinationRad * kDeg, 0, 'f', 2)
                                    .arg(declinationSource)
                              : tr("Declination unknown: no MAG_DEC parameter and no GPS fix"));
    rates_->setText(tr("Rates  p %1  q %2  r %3 °/s")
                        .arg(a.bodyRate[0] * kDeg, 6, 'f', 1)
                        .arg(a.bodyRate[1] * kDeg, 6, 'f', 1)
                        .arg(a.bodyRate[2] * kDeg, 6, 'f', 1));
    quaternion_->setText(tr("q  [%1  %2  %3  %4]")
                             .arg(a.q[0], 0, 'f', 4)
                             .arg(a.q[1], 0, 'f', 4)
                             .arg(a.q[2], 0, 'f', 4)
                             .arg(a.q[3], 0, 'f', 4));
    const double age = s.attitude.age(now);
    age_->setText(age > 1.0
                      ? tr("<b style='color:#d33'>Attitude stale: %1 s old</b>").arg(age, 0, 'f', 1)
                      : tr("Attitude age %1 ms").arg(age * 1000, 0, 'f', 0));
}

}  // namespace imu::ui
