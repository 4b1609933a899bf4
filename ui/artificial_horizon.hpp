#pragma once
// A 2D artificial horizon: sky and ground, pitch ladder every 10 deg, roll scale and pointer.
#include <QWidget>

namespace imu::ui {

class ArtificialHorizon : public QWidget {
    Q_OBJECT
  public:
    explicit ArtificialHorizon(QWidget* parent = nullptr);
    void setAttitude(double rollRad, double pitchRad);
    QSize sizeHint() const override { return {220, 220}; }
    QSize minimumSizeHint() const override { return {120, 120}; }

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    double roll_ = 0, pitch_ = 0;
};

}  // namespace imu::ui
