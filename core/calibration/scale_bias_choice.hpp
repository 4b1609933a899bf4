#pragma once
// Which per-axis S/B a calibration writes: by quality, not by habit. Each option's predicted
// heading error over a level turn is computed against the ellipsoid fit (the best model of the
// true distortion) with the residual noise added, like MagQuality does; an option passes when the
// collection passed every data gate, its own fit is valid and its heading error and residual are
// within the limits. The default is the passing option with the lowest heading error (normally
// the ellipsoid's diagonal); the paper's values stay selectable. Shared by the GUI wizard's
// Result page and `imustation-cli calibrate`.
#include <array>
#include <string>

#include "calibration/cal_json.hpp"
#include "calibration/mag_calibration.hpp"

namespace imu::calibration {

struct ScaleBiasOption {
    ScaleBiasSource source = ScaleBiasSource::Paper;
    double headingErrorRmsRad = 0;
    bool valid = false;  // the fit behind it worked
    bool passes = false;
};

struct ScaleBiasChoice {
    std::array<ScaleBiasOption, 3> options{};  // Paper, PaperSymmetric, Diagonal
    ScaleBiasSource preselected = ScaleBiasSource::Paper;
    std::string why;  // one sentence for the user
};

// "the paper's S/B", "the ellipsoid's diagonal", ...
const char* describe(ScaleBiasSource source);

ScaleBiasChoice chooseByQuality(const MagCalReport& report, const MagQualitySettings& limits);

}  // namespace imu::calibration
