#include "ui/attitude_freshness.hpp"

#include <QCoreApplication>
#include <QDateTime>
#include <QPainter>
#include <algorithm>

#include "vehicle/link_health.hpp"

namespace imu::ui {

AttitudeStatus attitudeStatus(const vehicle::Stamped<vehicle::AttitudeData>& attitude, double now) {
    if (!attitude.received())
        return {AttitudeFreshness::None,
                QCoreApplication::translate("AttitudeStatus", "no attitude yet")};
    const double age = attitude.age(now);
    if (age <= vehicle::kAttitudeStaleAfterS) return {AttitudeFreshness::Live, QString()};
    // Local wall-clock time of the last attitude, to the second: it does not change while stale.
    const QDateTime last = QDateTime::currentDateTime().addMSecs(-qint64(age * 1000));
    const qint64 lastS = last.toSecsSinceEpoch();
    return {AttitudeFreshness::Stale,
            QCoreApplication::translate("AttitudeStatus", "no data since %1")
                .arg(QDateTime::fromSecsSinceEpoch(lastS).toString(QStringLiteral("HH:mm:ss")))};
}

void paintFreshnessCover(QPainter& p, const QPointF& centre, double r,
                         const AttitudeStatus& status) {
    if (status.freshness == AttitudeFreshness::Live) return;
    p.save();
    p.resetTransform();
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    const bool none = status.freshness == AttitudeFreshness::None;
    p.setBrush(none ? QColor(70, 72, 76) : QColor(60, 62, 66, 175));
    p.drawEllipse(centre, r, r);
    QFont f = p.font();
    f.setBold(true);
    f.setPixelSize(std::max(10, int(r * 0.14)));
    p.setFont(f);
    p.setPen(none ? QColor(220, 220, 220) : QColor(255, 200, 90));
    const QRectF box(centre.x() - r * 0.8, centre.y() - r * 0.4, r * 1.6, r * 0.8);
    p.drawText(box, Qt::AlignCenter | Qt::TextWordWrap, status.text);
    p.restore();
}

}  // namespace imu::ui
