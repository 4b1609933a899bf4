#include "ui/heading_indicator.hpp"

#include <QPainter>
#include <cmath>

namespace imu::ui {
namespace {

double radiusFor(const QWidget& w) {
    return (std::min(w.width(), w.height()) - 4) / 2.0;
}

// A transparent square pixmap of side 2r + margin, in device pixels, painted with its origin at
// the centre.
QPixmap squarePixmap(double r, qreal dpr) {
    const int side = int(std::ceil(2 * r + 8));
    QPixmap pm(QSize(side, side) * dpr);
    pm.setDevicePixelRatio(dpr);
    pm.fill(Qt::transparent);
    return pm;
}

}  // namespace

HeadingIndicator::HeadingIndicator(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    // Filled by Qt before each paint, so the widgets below it are not repainted with it.
    setAutoFillBackground(true);
}

void HeadingIndicator::setHeading(double trueHeadingRad, double declinationRad) {
    const bool sameDeclination = std::abs(declinationRad - declination_) < 1e-4 ||
                                 (std::isnan(declinationRad) && std::isnan(declination_));
    if (std::abs(trueHeadingRad - heading_) < 1e-4 && sameDeclination) return;
    heading_ = trueHeadingRad;
    if (!sameDeclination) card_ = QPixmap();  // the magnetic marker sits on the card
    declination_ = declinationRad;
    update();
}

void HeadingIndicator::resizeEvent(QResizeEvent*) {
    card_ = QPixmap();
    overlay_ = QPixmap();
    headingShown_ = -1;
}

void HeadingIndicator::renderCard(double r) {
    card_ = squarePixmap(r, devicePixelRatioF());
    QPainter p(&card_);
    p.setRenderHint(QPainter::Antialiasing);
    p.translate(card_.width() / card_.devicePixelRatioF() / 2.0,
                card_.height() / card_.devicePixelRatioF() / 2.0);
    p.setPen(QPen(QColor(30, 30, 30), 3));
    p.setBrush(QColor(25, 28, 34));
    p.drawEllipse(QPointF(0, 0), r, r);
    QFont f = font();
    f.setPointSizeF(std::max(7.0, r / 11));
    f.setBold(true);
    p.setFont(f);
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
        p.rotate(declination_ * 180 / M_PI);
        p.setPen(QPen(QColor(80, 200, 255), 2));
        p.drawLine(QPointF(0, -r * 0.62), QPointF(0, -r * 0.45));
        p.drawText(QRectF(-r * 0.2, -r * 0.45, r * 0.4, r * 0.15), Qt::AlignCenter, "M");
    }
}

void HeadingIndicator::renderOverlay(double r) {
    overlay_ = squarePixmap(r, devicePixelRatioF());
    QPainter p(&overlay_);
    p.setRenderHint(QPainter::Antialiasing);
    p.translate(overlay_.width() / overlay_.devicePixelRatioF() / 2.0,
                overlay_.height() / overlay_.devicePixelRatioF() / 2.0);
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
}

void HeadingIndicator::setStatus(const AttitudeStatus& status) {
    if (status == status_) return;
    status_ = status;
    update();
}

void HeadingIndicator::paintEvent(QPaintEvent*) {
    const double r = radiusFor(*this);
    if (r <= 1) return;
    const QPointF centre(width() / 2.0, height() / 2.0);
    if (status_.freshness == AttitudeFreshness::None) {
        QPainter p(this);
        paintFreshnessCover(p, centre, r, status_);
        return;
    }
    if (card_.isNull()) renderCard(r);
    if (overlay_.isNull()) renderOverlay(r);
    const double headingDeg = heading_ * 180 / M_PI;

    QPainter p(this);
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.translate(width() / 2.0, height() / 2.0);
    const QSizeF half = card_.deviceIndependentSize() / 2;
    p.save();
    p.rotate(-headingDeg);
    p.drawPixmap(QPointF(-half.width(), -half.height()), card_);
    p.restore();
    p.drawPixmap(QPointF(-half.width(), -half.height()), overlay_);

    double shown = std::fmod(headingDeg, 360.0);
    if (shown < 0) shown += 360;
    const int shownDeg = int(std::lround(shown)) % 360;
    if (shownDeg != headingShown_) {
        headingShown_ = shownDeg;
        headingText_.setText(QString::asprintf("%03d°", shownDeg));
        headingText_.setTextFormat(Qt::PlainText);
        headingText_.prepare(QTransform(), font());
    }
    const QSizeF textSize = headingText_.size();
    p.setPen(Qt::white);
    p.drawStaticText(QPointF(-textSize.width() / 2, r * 0.425 - textSize.height() / 2),
                     headingText_);
    paintFreshnessCover(p, centre, r, status_);
}

}  // namespace imu::ui
