#include "ui/artificial_horizon.hpp"

#include <QPainter>
#include <QRegion>
#include <cmath>

namespace imu::ui {
namespace {

constexpr double kVisiblePitchDeg = 40;  // +-40 deg of pitch across the radius
constexpr int kLadderDeg = 80;
constexpr double kLabelWidth = 33;

QPixmap transparentPixmap(QSizeF size, qreal dpr) {
    QPixmap pm((size * dpr).toSize());
    pm.setDevicePixelRatio(dpr);
    pm.fill(Qt::transparent);
    return pm;
}

QPointF centreOf(const QPixmap& pm) {
    return {pm.width() / pm.devicePixelRatioF() / 2.0, pm.height() / pm.devicePixelRatioF() / 2.0};
}

}  // namespace

ArtificialHorizon::ArtificialHorizon(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    // Filled by Qt before each paint, so the widgets below it are not repainted with it.
    setAutoFillBackground(true);
}

void ArtificialHorizon::setAttitude(double rollRad, double pitchRad) {
    if (std::abs(rollRad - roll_) < 1e-4 && std::abs(pitchRad - pitch_) < 1e-4) return;
    roll_ = rollRad;
    pitch_ = pitchRad;
    update();
}

void ArtificialHorizon::resizeEvent(QResizeEvent*) {
    ladder_ = QPixmap();
    overlay_ = QPixmap();
}

void ArtificialHorizon::renderLadder(double r) {
    const double pxPerDeg = r / kVisiblePitchDeg;
    const double halfWidth = r * 0.35 + kLabelWidth + 3;
    const double halfHeight = kLadderDeg * pxPerDeg + 12;
    ladder_ = transparentPixmap(QSizeF(2 * halfWidth, 2 * halfHeight), devicePixelRatioF());
    QPainter p(&ladder_);
    p.setRenderHint(QPainter::Antialiasing);
    p.translate(centreOf(ladder_));
    QFont f = font();
    f.setPointSizeF(std::max(7.0, r / 14));
    p.setFont(f);
    p.setPen(QPen(Qt::white, 1.5));
    for (int deg = -kLadderDeg; deg <= kLadderDeg; deg += 10) {
        if (deg == 0) continue;
        const double y = -deg * pxPerDeg;
        const double w = (deg % 20 == 0) ? r * 0.35 : r * 0.18;
        p.drawLine(QPointF(-w, y), QPointF(w, y));
        if (deg % 20 == 0) {
            const QString label = QString::number(std::abs(deg));
            p.drawText(QRectF(w + 3, y - 10, 30, 20), Qt::AlignVCenter | Qt::AlignLeft, label);
            p.drawText(QRectF(-w - 33, y - 10, 30, 20), Qt::AlignVCenter | Qt::AlignRight, label);
        }
    }
}

void ArtificialHorizon::renderOverlay(double r) {
    overlay_ = transparentPixmap(QSizeF(2 * r + 8, 2 * r + 8), devicePixelRatioF());
    QPainter p(&overlay_);
    p.setRenderHint(QPainter::Antialiasing);
    p.translate(centreOf(overlay_));
    // Roll scale.
    p.setPen(QPen(Qt::white, 2));
    for (int deg : {-60, -45, -30, -20, -10, 0, 10, 20, 30, 45, 60}) {
        p.save();
        p.rotate(deg);
        const double len = (deg % 30 == 0) ? r * 0.1 : r * 0.06;
        p.drawLine(QPointF(0, -r + 2), QPointF(0, -r + 2 + len));
        p.restore();
    }
    // The fixed aircraft symbol.
    p.setPen(QPen(QColor(255, 210, 0), 4, Qt::SolidLine, Qt::RoundCap));
    p.drawLine(QPointF(-r * 0.45, 0), QPointF(-r * 0.15, 0));
    p.drawLine(QPointF(-r * 0.15, 0), QPointF(0, r * 0.08));
    p.drawLine(QPointF(0, r * 0.08), QPointF(r * 0.15, 0));
    p.drawLine(QPointF(r * 0.15, 0), QPointF(r * 0.45, 0));
    p.setPen(QPen(QColor(30, 30, 30), 3));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(QPointF(0, 0), r, r);
}

void ArtificialHorizon::setStatus(const AttitudeStatus& status) {
    if (status == status_) return;
    status_ = status;
    update();
}

void ArtificialHorizon::paintEvent(QPaintEvent*) {
    const double side = std::min(width(), height()) - 4;
    const double r = side / 2;
    if (r <= 1) return;
    const QPointF c(width() / 2.0, height() / 2.0);
    if (status_.freshness == AttitudeFreshness::None) {
        QPainter p(this);
        paintFreshnessCover(p, c, r, status_);
        return;
    }
    if (ladder_.isNull()) renderLadder(r);
    if (overlay_.isNull()) renderOverlay(r);
    const double pxPerDeg = r / kVisiblePitchDeg;
    const double rollDeg = roll_ * 180 / M_PI, pitchDeg = pitch_ * 180 / M_PI;

    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.translate(c);
    p.rotate(-rollDeg);
    // Sky is the disc; ground the part of it below the horizon line, which lies at distance
    // `offset` below the centre in the rolled frame: a chord, so no clip path is needed.
    const QRectF disc(-r, -r, 2 * r, 2 * r);
    const double offset = pitchDeg * pxPerDeg;
    const QColor sky(70, 140, 215), ground(140, 95, 50);
    p.setPen(Qt::NoPen);
    p.setBrush(offset <= -r ? ground : sky);
    p.drawEllipse(disc);
    if (std::abs(offset) < r) {
        const double halfAngleDeg = std::acos(offset / r) * 180 / M_PI;
        p.setBrush(ground);
        p.drawChord(disc, int(std::lround((270 - halfAngleDeg) * 16)),
                    int(std::lround(2 * halfAngleDeg * 16)));
        const double halfChord = std::sqrt(r * r - offset * offset);
        p.setPen(QPen(Qt::white, 2));
        p.drawLine(QPointF(-halfChord, offset), QPointF(halfChord, offset));
    }

    // The ladder, cut at the rim (a pixel-exact clip region is cheap, unlike a path).
    p.save();
    p.resetTransform();
    const QRect rim = QRectF(c.x() - r + 1, c.y() - r + 1, 2 * r - 2, 2 * r - 2).toRect();
    p.setClipRegion(QRegion(rim, QRegion::Ellipse));
    p.translate(c);
    p.rotate(-rollDeg);
    p.translate(0, offset);
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawPixmap(-centreOf(ladder_), ladder_);
    p.restore();

    // Roll pointer (turns with the horizon).
    QPolygonF pointer;
    pointer << QPointF(0, -r + r * 0.12) << QPointF(-r * 0.05, -r + r * 0.2)
            << QPointF(r * 0.05, -r + r * 0.2);
    p.setBrush(Qt::yellow);
    p.setPen(Qt::NoPen);
    p.drawPolygon(pointer);

    p.resetTransform();
    p.drawPixmap(c - centreOf(overlay_), overlay_);
    paintFreshnessCover(p, c, r, status_);
}

}  // namespace imu::ui
