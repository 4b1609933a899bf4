#pragma once
// The fixed frame errors of an optical (motion capture) reference, fitted to an estimate. The
// reference's body axes are its markers', mounted on the sensor with a small constant rotation,
// and its world is often the body's first pose (identity at the start), tilted against gravity
// by that pose's tilt. Both are constant over a recording and show up as an inclination error
// that follows the motion (a misalignment about body x is tilt while the board is level, heading
// once it has turned 90 deg about y). The reference corrected by them is
//     q' = W q M,  W a rotation about a horizontal world axis, M a rotation in body axes,
// with W and M chosen so the corrected reference's vertical (in body axes) is nearest the
// estimate's, least squares over the run. A diagnostic: it shows how much of a filter's
// inclination figure is the reference's frames. It cannot tell a filter's own constant error in
// those frames from the reference's (an accelerometer offset tilts the estimate in body axes).
#include <vector>

#include "estimation/accuracy.hpp"
#include "math/quaternion.hpp"

namespace imu::estimation {

struct ReferenceFrames {
    quat::Quat<double> worldTilt = quat::identity<double>();  // W
    quat::Quat<double> mounting = quat::identity<double>();   // M
    std::size_t pairs = 0;  // estimates scored against the reference
    int iterations = 0;     // Gauss-Newton steps taken
};

// pairs: truth and estimate in the same earth frame with a vertical z (NED or ENU) and the same
// body axes. Heading is not used (it is the one thing W and M leave free).
ReferenceFrames fitReferenceFrames(const std::vector<AttitudePair>& pairs);

// The truth corrected by the fitted frames: W q M for every record.
std::vector<AttitudeRecord> correctedReference(const std::vector<AttitudeRecord>& truth,
                                               const ReferenceFrames& frames);

}  // namespace imu::estimation
