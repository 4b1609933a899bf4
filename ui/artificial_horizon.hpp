#pragma once
// A 2D artificial horizon: sky and ground, pitch ladder every 10 deg, roll scale and pointer.
//
// The pitch ladder (lines and numbers) and the fixed parts (roll scale, aircraft symbol, rim) are
// drawn once into pixmaps for each size; a frame fills sky and ground and blits the ladder moved.
#include <QPixmap>
#include <QWidget>

#include "ui/attitude_freshness.hpp"

namespace imu::ui {

class ArtificialHorizon : public QWidget {
    Q_OBJECT
  public:
    explicit ArtificialHorizon(QWidget* parent = nullptr);
    void setAttitude(double rollRad, double pitchRad);
    // Live draws the attitude; Stale greys it with the text; None draws no attitude at all.
    void setStatus(const AttitudeStatus& status);
    const AttitudeStatus& status() const { return status_; }
    QSize sizeHint() const override { return {220, 220}; }
    QSize minimumSizeHint() const override { return {120, 120}; }

  protected:
    void paintEvent(QPaintEvent*) override;
    void resizeEvent(QResizeEvent*) override;

  private:
    void renderLadder(double r);
    void renderOverlay(double r);
    double roll_ = 0, pitch_ = 0;
    QPixmap ladder_;  // centred on the 0 deg line; empty when it must be drawn again
    QPixmap overlay_;
    AttitudeStatus status_{AttitudeFreshness::None,
                           tr("no attitude yet")};  // centred on the widget
};

}  // namespace imu::ui
