#pragma once
// Whether what the instruments, the 3D view and the numbers show is live: an attitude older than
// vehicle::kAttitudeStaleAfterS is stale (drawn greyed, "no data since 12:03:41"); before the
// first one there is nothing to show ("no attitude yet"), never a level attitude that was not
// received.
#include <QString>

#include "vehicle/vehicle_state.hpp"

class QPainter;
class QPointF;

namespace imu::ui {

enum class AttitudeFreshness { None, Stale, Live };

struct AttitudeStatus {
    AttitudeFreshness freshness = AttitudeFreshness::None;
    QString text;  // "no attitude yet", "no data since 12:03:41"; empty when live
    bool operator==(const AttitudeStatus&) const = default;
};

AttitudeStatus attitudeStatus(const vehicle::Stamped<vehicle::AttitudeData>& attitude, double now);

// Covers a round instrument of radius r: opaque grey with the text when there is no attitude,
// translucent grey (the last attitude shows through, greyed) with the text when stale.
void paintFreshnessCover(QPainter& p, const QPointF& centre, double r,
                         const AttitudeStatus& status);

}  // namespace imu::ui
