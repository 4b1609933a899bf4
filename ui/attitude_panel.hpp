#pragma once
// Attitude in numbers (roll, pitch, yaw, true heading, rates) beside the two instruments.
#include <QWidget>

#include "vehicle/vehicle_state.hpp"

class QLabel;

namespace imu::ui {

class ArtificialHorizon;
class HeadingIndicator;

struct DisplayedAttitude {
    double rollDeg = 0, pitchDeg = 0, yawDeg = 0, trueHeadingDeg = 0;
    double timeBootS = -1;  // of the sample shown; < 0 before the first
};

class AttitudePanel : public QWidget {
    Q_OBJECT
  public:
    explicit AttitudePanel(QWidget* parent = nullptr);
    // declinationRad NaN when unknown; declinationSource says where it came from.
    void refresh(const vehicle::VehicleSnapshot& s, double now, double declinationRad,
                 const QString& declinationSource);
    const DisplayedAttitude& displayed() const { return displayed_; }
    QString rollText() const;

  private:
    ArtificialHorizon* horizon_;
    HeadingIndicator* heading_;
    QLabel* roll_;
    QLabel* pitch_;
    QLabel* yaw_;
    QLabel* trueHeading_;
    QLabel* declination_;
    QLabel* rates_;
    QLabel* quaternion_;
    QLabel* age_;
    DisplayedAttitude displayed_;
};

}  // namespace imu::ui
