#include "ui/gps_panel.hpp"

#include <qcustomplot.h>
#include <QDateTime>
#include <QFormLayout>
#include <QVBoxLayout>
#include <cmath>

#include "geo/date.hpp"
#include "geo/wmm.hpp"
#include "math/units.hpp"
#include "ui/live_label.hpp"

namespace imu::ui {
namespace {

constexpr int kMaxTrackPoints = 3000;
constexpr double kTextIntervalS = 0.2;
const QColor kFixColour(0x1a, 0x8a, 0x2a), kNoFixColour(0xcc, 0x22, 0x22);

QString fixName(int fixType) {
    switch (fixType) {
        case 0:
            return QObject::tr("NO GPS");
        case 1:
            return QObject::tr("NO FIX");
        case 2:
            return QObject::tr("2D fix");
        case 3:
            return QObject::tr("3D fix");
        case 4:
            return QObject::tr("DGPS");
        case 5:
            return QObject::tr("RTK float");
        case 6:
            return QObject::tr("RTK fixed");
        default:
            return QObject::tr("fix type %1").arg(fixType);
    }
}

}  // namespace

GpsPanel::GpsPanel(QWidget* parent) : QWidget(parent) {
    fix_ = new LiveLabel(tr("RTK float"), this);
    QFont big = fix_->font();
    big.setPointSizeF(big.pointSizeF() * 1.4);
    big.setBold(true);
    fix_->setFont(big);
    fix_->setText(tr("NO GPS DATA"), kNoFixColour);
    sats_ = new LiveLabel(QStringLiteral("99"), this);
    hdop_ = new LiveLabel(QStringLiteral("99.99"), this);
    position_ = new LiveLabel(QStringLiteral("89.9999999°N  179.9999999°W"), this);
    altitude_ = new LiveLabel(QStringLiteral("-9999.9 m"), this);
    speed_ = new LiveLabel(QStringLiteral("999.99 m/s  359.9°"), this);
    age_ = new LiveLabel(tr("fix lost 9999.9 s ago"), this);
    wmm_ = new LiveLabel(tr("D -12.34°  I -89.99°  F 99999 nT"), this);
    for (LiveLabel* l : {sats_, hdop_, position_, altitude_, speed_, age_})
        l->setText(QStringLiteral("--"));
    wmm_->setText(tr("WMM: waiting for a fix"));

    auto* form = new QFormLayout();
    form->addRow(tr("Fix"), fix_);
    form->addRow(tr("Satellites"), sats_);
    form->addRow(tr("HDOP"), hdop_);
    form->addRow(tr("Position"), position_);
    form->addRow(tr("Altitude (MSL)"), altitude_);
    form->addRow(tr("Speed / course"), speed_);
    form->addRow(tr("Age of fix"), age_);
    form->addRow(tr("Field (WMM)"), wmm_);

    track_ = new QCustomPlot(this);
    track_->setMinimumHeight(160);
    trackCurve_ = new QCPCurve(track_->xAxis, track_->yAxis);
    trackCurve_->setPen(QPen(QColor(30, 110, 200), 1.5));
    track_->xAxis->setLabel(tr("east (m)"));
    track_->yAxis->setLabel(tr("north (m)"));
    track_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(track_, 1);
}

QColor GpsPanel::fixColour() const {
    return fix_->color();
}

QString GpsPanel::fixText() const {
    return fix_->text();
}

void GpsPanel::refresh(const vehicle::VehicleSnapshot& s, double now, bool modelReady) {
    if (!s.gps.received()) {
        fix_->setText(tr("NO GPS DATA"), kNoFixColour);
        return;
    }
    const auto& g = s.gps.value;
    fix_->setText(fixName(g.fixType), g.hasFix() ? kFixColour : kNoFixColour);
    // Tabbed away, or less than kTextIntervalS since the last text: only what others read (the
    // field at the fix) and the track keep going.
    const bool textDue = std::abs(now - textAt_) >= kTextIntervalS;
    if (!isVisible() || !textDue) {
        if (s.lastFixAt >= 0) {
            if (modelReady) updateField(s.lastFix, now);
            updateTrack(s.lastFix, s.lastFixAt);
        }
        return;
    }
    textAt_ = now;
    sats_->setText(QString::number(g.satellites));
    hdop_->setText(g.hdop < 0 ? tr("unknown") : QString::number(g.hdop, 'f', 2));
    if (s.lastFixAt < 0) {
        position_->setText(tr("no fix yet"));
        altitude_->setText(QStringLiteral("--"));
        speed_->setText(QStringLiteral("--"));
        age_->setText(tr("never had a fix"));
        return;
    }
    const auto& f = s.lastFix;
    position_->setText(QStringLiteral("%1°%2  %3°%4")
                           .arg(std::abs(f.latDeg), 0, 'f', 7)
                           .arg(f.latDeg >= 0 ? "N" : "S")
                           .arg(std::abs(f.lonDeg), 0, 'f', 7)
                           .arg(f.lonDeg >= 0 ? "E" : "W"));
    altitude_->setText(QStringLiteral("%1 m").arg(f.altM, 0, 'f', 1));
    speed_->setText(QStringLiteral("%1 m/s  %2°")
                        .arg(f.speedMps, 0, 'f', 2)
                        .arg(units::radToDeg(f.courseRad), 0, 'f', 1));
    const double age = now - s.lastFixAt;
    if (g.hasFix())
        age_->setText(tr("%1 s").arg(age, 0, 'f', 1));
    else
        age_->setText(tr("fix lost %1 s ago").arg(age, 0, 'f', 1), kNoFixColour);
    if (modelReady) updateField(f, now);
    updateTrack(f, s.lastFixAt);
}

void GpsPanel::updateField(const vehicle::GpsInput& fix, double now) {
    if (now - fieldComputedAt_ < 1.0) return;  // once a second is plenty
    fieldComputedAt_ = now;
    // GPS_RAW_INT's time_usec is UNIX time or time since boot: only a time after 2001 is a
    // date (the firmware sends its boot time; the computer's clock then stands in).
    constexpr double kYear2001S = 978307200;
    const QDate date = fix.timeS > kYear2001S
                           ? QDateTime::fromSecsSinceEpoch(qint64(fix.timeS), Qt::UTC).date()
                           : QDate::currentDate();
    const double year = geo::decimalYear(geo::CalendarDate{date.year(), date.month(), date.day()});
    // GPS_RAW_INT altitude is MSL; the geoid separation (< 100 m) barely moves the field.
    const auto field = geo::magneticField({fix.latDeg, fix.lonDeg, fix.altM}, year);
    if (!field) {
        field_.reset();
        wmm_->setText(tr("WMM unavailable: %1").arg(QString::fromStdString(field.error())));
        return;
    }
    field_ = FieldAtFix{field->declinationRad, field->inclinationRad, field->totalNt};
    wmm_->setText(tr("D %1°  I %2°  F %3 nT")
                      .arg(units::radToDeg(field->declinationRad), 0, 'f', 2)
                      .arg(units::radToDeg(field->inclinationRad), 0, 'f', 2)
                      .arg(field->totalNt, 0, 'f', 0));
}

void GpsPanel::updateTrack(const vehicle::GpsInput& fix, double fixAt) {
    if (fixAt == lastTrackFixAt_) return;
    lastTrackFixAt_ = fixAt;
    if (!origin_) origin_.emplace(fix.latDeg, fix.lonDeg, fix.altM);
    double east = 0, north = 0, up = 0;
    origin_->Forward(fix.latDeg, fix.lonDeg, fix.altM, east, north, up);
    auto data = trackCurve_->data();
    data->add(QCPCurveData(data->size(), east, north));
    if (data->size() > kMaxTrackPoints)
        data->removeBefore(data->at(data->size() - kMaxTrackPoints)->t);
    bool ok = false;
    QCPRange ex = trackCurve_->getKeyRange(ok), nr = trackCurve_->getValueRange(ok);
    const double half = std::max({5.0, ex.size() / 2 + 2, nr.size() / 2 + 2});
    track_->xAxis->setRange(ex.center() - half, ex.center() + half);
    track_->yAxis->setRange(nr.center() - half, nr.center() + half);
    track_->yAxis->setScaleRatio(track_->xAxis, 1.0);
    if (isVisible()) track_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace imu::ui
