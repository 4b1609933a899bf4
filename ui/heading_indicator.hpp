#pragma once
// A compass card that turns under a fixed lubber line: shows the true heading, with a marker for
// magnetic north when the declination is known.
//
// The card (ticks, letters, magnetic marker) and the fixed symbols are drawn once into pixmaps
// when the size or the declination changes; a frame only blits the card turned and one number.
#include <QPixmap>
#include <QStaticText>
#include <QWidget>

#include "ui/attitude_freshness.hpp"

namespace imu::ui {

class HeadingIndicator : public QWidget {
    Q_OBJECT
  public:
    explicit HeadingIndicator(QWidget* parent = nullptr);
    // trueHeadingRad: from true north, clockwise. declinationRad: NaN when unknown.
    void setHeading(double trueHeadingRad, double declinationRad);
    // Live draws the attitude; Stale greys it with the text; None draws no attitude at all.
    void setStatus(const AttitudeStatus& status);
    const AttitudeStatus& status() const { return status_; }
    QSize sizeHint() const override { return {220, 220}; }
    QSize minimumSizeHint() const override { return {120, 120}; }

  protected:
    void paintEvent(QPaintEvent*) override;
    void resizeEvent(QResizeEvent*) override;

  private:
    void renderCard(double r);
    void renderOverlay(double r);
    double heading_ = 0;
    double declination_ = 0;
    QPixmap card_;  // turns with the heading; empty when it must be drawn again
    QPixmap overlay_;
    AttitudeStatus status_{AttitudeFreshness::None,
                           tr("no attitude yet")};  // lubber line and aircraft, fixed
    QStaticText headingText_;
    int headingShown_ = -1;  // whole degrees in headingText_
};

}  // namespace imu::ui
