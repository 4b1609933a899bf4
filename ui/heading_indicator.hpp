#pragma once
// A compass card that turns under a fixed lubber line: shows the true heading, with a marker for
// magnetic north when the declination is known.
#include <QWidget>

namespace imu::ui {

class HeadingIndicator : public QWidget {
    Q_OBJECT
  public:
    explicit HeadingIndicator(QWidget* parent = nullptr);
    // trueHeadingRad: from true north, clockwise. declinationRad: NaN when unknown.
    void setHeading(double trueHeadingRad, double declinationRad);
    QSize sizeHint() const override { return {220, 220}; }
    QSize minimumSizeHint() const override { return {120, 120}; }

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    double heading_ = 0;
    double declination_ = 0;
};

}  // namespace imu::ui
