#include "ui/artificial_horizon.hpp"

#include <QPainter>
#include <QPainterPath>
#include <cmath>

namespace imu::ui {

ArtificialHorizon::ArtificialHorizon(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ArtificialHorizon::setAttitude(double rollRad, double pitchRad) {
    if (std::abs(rollRad - roll_) < 1e-4 && std::abs(pitchRad - pitch_) < 1e-4) return;
    roll_ = rollRad;
    pitch_ = pitchRad;
    update();
}

void ArtificialHorizon::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const double side = std::min(width(), height()) - 4;
    const double r = side / 2;
    const QPointF c(width() / 2.0, height() / 2.0);
    const double pxPerDeg = r / 40.0;  // +-40 deg of pitch visible
    const double rollDeg = roll_ * 180 / M_PI, pitchDeg = pitch_ * 180 / M_PI;

    QPainterPath clip;
    clip.addEllipse(c, r, r);
    p.setClipPath(clip);
    p.translate(c);
    p.save();
    p.rotate(-rollDeg);
    p.translate(0, pitchDeg * pxPerDeg);
    p.fillRect(QRectF(-2 * r, -4 * r, 4 * r, 4 * r), QColor(70, 140, 215));
    p.fillRect(QRectF(-2 * r, 0, 4 * r, 4 * r), QColor(140, 95, 50));
    p.setPen(QPen(Qt::white, 2));
    p.drawLine(QPointF(-2 * r, 0), QPointF(2 * r, 0));
    QFont f = font();
    f.setPointSizeF(std::max(7.0, r / 14));
    p.setFont(f);
    for (int deg = -80; deg <= 80; deg += 10) {
        if (deg == 0) continue;
        const double y = -deg * pxPerDeg;
        const double w = (deg % 20 == 0) ? r * 0.35 : r * 0.18;
        p.setPen(QPen(Qt::white, 1.5));
        p.drawLine(QPointF(-w, y), QPointF(w, y));
        if (deg % 20 == 0) {
            const QString label = QString::number(std::abs(deg));
            p.drawText(QRectF(w + 3, y - 10, 30, 20), Qt::AlignVCenter | Qt::AlignLeft, label);
            p.drawText(QRectF(-w - 33, y - 10, 30, 20), Qt::AlignVCenter | Qt::AlignRight, label);
        }
    }
    p.restore();

    // Roll scale (fixed) and pointer (turns with the horizon).
    p.setPen(QPen(Qt::white, 2));
    for (int deg : {-60, -45, -30, -20, -10, 0, 10, 20, 30, 45, 60}) {
        p.save();
        p.rotate(deg);
        const double len = (deg % 30 == 0) ? r * 0.1 : r * 0.06;
        p.drawLine(QPointF(0, -r + 2), QPointF(0, -r + 2 + len));
        p.restore();
    }
    p.save();
    p.rotate(-rollDeg);
    QPolygonF pointer;
    pointer << QPointF(0, -r + r * 0.12) << QPointF(-r * 0.05, -r + r * 0.2)
            << QPointF(r * 0.05, -r + r * 0.2);
    p.setBrush(Qt::yellow);
    p.setPen(Qt::NoPen);
    p.drawPolygon(pointer);
    p.restore();

    // The fixed aircraft symbol.
    p.setPen(QPen(QColor(255, 210, 0), 4, Qt::SolidLine, Qt::RoundCap));
    p.drawLine(QPointF(-r * 0.45, 0), QPointF(-r * 0.15, 0));
    p.drawLine(QPointF(-r * 0.15, 0), QPointF(0, r * 0.08));
    p.drawLine(QPointF(0, r * 0.08), QPointF(r * 0.15, 0));
    p.drawLine(QPointF(r * 0.15, 0), QPointF(r * 0.45, 0));
    p.setClipping(false);
    p.setPen(QPen(QColor(30, 30, 30), 3));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(QPointF(0, 0), r, r);
}

}  // namespace imu::ui
