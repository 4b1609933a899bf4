#pragma once
// GPS: fix type, satellites, HDOP, position, speed, course, age of the fix; the WMM field at the
// fix (declination, inclination, total intensity); a small east/north track in metres.
#include <GeographicLib/LocalCartesian.hpp>
#include <QWidget>
#include <atomic>
#include <optional>

#include "vehicle/vehicle_state.hpp"

class QColor;
class QCustomPlot;
class QCPCurve;

namespace imu::ui {

class LiveLabel;

struct FieldAtFix {
    double declinationRad = 0;
    double inclinationRad = 0;
    double totalNt = 0;
};

class GpsPanel : public QWidget {
    Q_OBJECT
  public:
    explicit GpsPanel(QWidget* parent = nullptr);
    // modelReady: the WMM has been loaded (off the GUI thread) and may be evaluated.
    void refresh(const vehicle::VehicleSnapshot& s, double now, bool modelReady);
    // The WMM field at the last fix, when there is one.
    const std::optional<FieldAtFix>& fieldAtFix() const { return field_; }
    QString fixText() const;
    // Green with a 2D/3D fix, red without.
    QColor fixColour() const;

  private:
    void updateField(const vehicle::GpsInput& fix, double now);
    void updateTrack(const vehicle::GpsInput& fix, double fixAt);

    LiveLabel* fix_;
    LiveLabel* sats_;
    LiveLabel* hdop_;
    LiveLabel* position_;
    LiveLabel* altitude_;
    LiveLabel* speed_;
    LiveLabel* age_;
    LiveLabel* wmm_;
    QCustomPlot* track_;
    QCPCurve* trackCurve_;
    std::optional<FieldAtFix> field_;
    double fieldComputedAt_ = -1e9;
    std::optional<GeographicLib::LocalCartesian> origin_;
    double lastTrackFixAt_ = -1;
    double textAt_ = -1e9;  // when the labels other than the fix were last written
};

}  // namespace imu::ui
