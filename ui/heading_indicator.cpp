#include "ui/heading_indicator.hpp"

#include <QPainter>
#include <cmath>

namespace imu::ui {

HeadingIndicator::HeadingIndicator(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void HeadingIndicator::setHeading(double trueHeadingRad, double declinationRad) {
    if (std::abs(trueHeadingRad - heading_) < 1e-4 &&
        (std::abs(declinationRad - declination_) < 1e-4 ||
         (std::isnan(declinationRad) && std::isnan(declination_))))
        return;
    heading_ = trueHeadingRad;
    declination_ = declinationRad;
    update();
}

void HeadingIndicator::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const double r = (std::min(width(), height()) - 4) / 2.0;
    p.translate(width() / 2.0, height() / 2.0);
    p.setPen(QPen(QColor(30, 30, 30), 3));
    p.setBrush(QColor(25, 28, 34));
    p.drawEllipse(QPointF(0, 0), r, r);

    const double headingDeg = heading_ * 180 / M_PI;
    QFont f = font();
    f.setPointSizeF(std::max(7.0, r / 11));
    f.setBold(true);
    p.setFont(f);
    p.save();
    p.rotate(-headingDeg);
    for (int deg = 0; deg < 360; deg += 5) {
        p.save();
        p.rotate(deg);
        const bool major = deg % 30 == 0;
        p.setPen(QPen(Qt::white, major ? 2 : 1));
        p.drawLine(QPointF(0, -r + 2), QPointF(0, -r + (major ? r * 0.12 : r * 0.06)));
        if (major) {
            static const char* const names[] = {"N", "3",  "6",  "E", "12", "15",
                                                "S", "21", "24", "W", "30", "33"};
            p.setPen(deg == 0 ? QColor(240, 80, 70) : QColor(Qt::white));
            p.drawText(QRectF(-r * 0.2, -r * 0.86, r * 0.4, r * 0.2), Qt::AlignCenter,
                       names[deg / 30]);
        }
        p.restore();
    }
    if (!std::isnan(declination_)) {
        // Magnetic north sits at the declination east of true north.
        p.save();
        p.rotate(declination_ * 180 / M_PI);
        p.setPen(QPen(QColor(80, 200, 255), 2));
        p.drawLine(QPointF(0, -r * 0.62), QPointF(0, -r * 0.45));
        p.drawText(QRectF(-r * 0.2, -r * 0.45, r * 0.4, r * 0.15), Qt::AlignCenter, "M");
        p.restore();
    }
    p.restore();

    // Fixed lubber line and a small aircraft.
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 210, 0));
    QPolygonF lubber;
    lubber << QPointF(0, -r + 2) << QPointF(-r * 0.06, -r - 2 + r * 0.14)
           << QPointF(r * 0.06, -r - 2 + r * 0.14);
    p.drawPolygon(lubber);
    p.setPen(QPen(QColor(255, 210, 0), 3, Qt::SolidLine, Qt::RoundCap));
    p.drawLine(QPointF(0, -r * 0.25), QPointF(0, r * 0.25));
    p.drawLine(QPointF(-r * 0.2, -r * 0.02), QPointF(r * 0.2, -r * 0.02));
    p.drawLine(QPointF(-r * 0.08, r * 0.22), QPointF(r * 0.08, r * 0.22));
    p.setPen(Qt::white);
    double shown = std::fmod(headingDeg, 360.0);
    if (shown < 0) shown += 360;
    p.drawText(QRectF(-r * 0.4, r * 0.3, r * 0.8, r * 0.25), Qt::AlignCenter,
               QString::asprintf("%03.0f°", shown));
}

}  // namespace imu::ui
