#pragma once
// Shared by magcal and calibrate: the calibration report as text, and the WMM field from the
// command line's --lat --lon [--alt] --date [--model-dir].
#include <optional>
#include <string>

#include "args.hpp"
#include "calibration/mag_calibration.hpp"
#include "calibration/scale_bias_choice.hpp"
#include "command.hpp"

namespace imu::cli {

void printMagCalReport(const calibration::MagCalReport& r,
                       const std::optional<calibration::ExpectedField>& expected,
                       std::size_t badRows);

// The S/B options with their predicted heading error, and which one is recommended and why.
void printScaleBiasChoice(const calibration::ScaleBiasChoice& choice);

// Empty `expected` when no location option is given. --date may be left out when defaultDate is
// set (YYYY-MM-DD). Returns kExitOk, or the exit code with `error` set.
int expectedFieldFromArgs(Args& args, const std::optional<std::string>& defaultDate,
                          std::optional<calibration::ExpectedField>& expected, std::string& error);

}  // namespace imu::cli
