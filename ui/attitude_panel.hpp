#pragma once
// Attitude in numbers (roll, pitch, yaw, true heading, rates) beside the two
// instruments.
#include <QWidget>
#include <optional>

#include "ui/attitude_freshness.hpp"
#include "vehicle/vehicle_state.hpp"

namespace imu::ui {
class LiveLabel;
}

namespace imu::ui {

class ArtificialHorizon;
class HeadingIndicator;

struct DisplayedAttitude {
    double rollDeg = 0, pitchDeg = 0, yawDeg = 0, trueHeadingDeg = 0;
    double timeBootS = -1;  // of the sample shown; < 0 before the first
};

// Which declination turns magnetic yaw into true heading. The firmware's
// MAG_DEC (degrees, east positive) when it is set; its default 0 usually means
// "never set", so then the WMM declination at the GPS fix is preferred; a zero
// MAG_DEC is used only without a fix. NaN when neither.
struct DeclinationChoice {
    double rad = 0;
    QString source;  // for the panel: "MAG_DEC parameter", "WMM at the GPS fix", ...
};
DeclinationChoice chooseDeclination(std::optional<double> magDecDeg,
                                    std::optional<double> wmmAtFixRad);

class AttitudePanel : public QWidget {
    Q_OBJECT
  public:
    explicit AttitudePanel(QWidget* parent = nullptr);
    // declinationRad NaN when unknown; declinationSource says where it came from.
    void refresh(const vehicle::VehicleSnapshot& s, double now, double declinationRad,
                 const QString& declinationSource);
    const DisplayedAttitude& displayed() const { return displayed_; }
    QString rollText() const;
    QString ageText() const;
    // What the instruments show: live, stale (greyed) or no attitude yet.
    const AttitudeStatus& status() const { return status_; }
    QColor rollColor() const;
    QString declinationText() const;

  private:
    ArtificialHorizon* horizon_;
    HeadingIndicator* heading_;
    LiveLabel* roll_;
    LiveLabel* pitch_;
    LiveLabel* yaw_;
    LiveLabel* trueHeading_;
    LiveLabel* declination_;
    LiveLabel* rates_;
    LiveLabel* quaternion_;
    LiveLabel* age_;
    DisplayedAttitude displayed_;
    AttitudeStatus status_;
    double detailsAt_ = -1e9;  // when rates, quaternion and age were last written
    AttitudeFreshness detailsFreshness_ = AttitudeFreshness::None;  // and in which state
};

}  // namespace imu::ui
