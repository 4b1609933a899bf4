// The calibration JSON reader (core/calibration/cal_json) over arbitrary text. Invariants: it
// answers (a file or a message, never a crash or undefined behaviour); a file it accepts holds
// a known gain, finite S and B in "chosen", and writes out and reads back accepted.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "calibration/cal_json.hpp"
#include "calibration/hmc5883l_scale.hpp"
#include "fuzz_check.hpp"

using namespace imu::calibration;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const auto r = readCalibrationJson(text);
    if (!r) {
        FUZZ_CHECK(!r.error().empty());
        return 0;
    }
    const CalibrationFile& f = *r;
    FUZZ_CHECK(f.magGain >= 0 && f.magGain < imu::gy85::hmc5883l::kGainCount);
    FUZZ_CHECK(f.chosen.scale.allFinite() && f.chosen.offset.allFinite());
    FUZZ_CHECK(f.result.coverageCells >= 0);
    FUZZ_CHECK(f.samples.mag.size() == f.samples.magValid.size());
    const auto again = readCalibrationJson(writeCalibrationJson(f));
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(again->magGain == f.magGain);
    FUZZ_CHECK(again->samples.mag.size() == f.samples.mag.size());
    FUZZ_CHECK(again->result.totalSamples == f.result.totalSamples);
    return 0;
}
