// The IMU CSV reader (and the attitude CSV reader) over arbitrary text. Invariants: every good
// row is finite (the README: NaN/inf are rejected), diagnostics are bounded, and what was read
// writes out and reads back to the same numbers (the writer once overflowed its buffer on rows
// the reader accepts).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_check.hpp"
#include "io/imu_csv.hpp"

using namespace imu;
using namespace imu::io;

namespace {

// The writer prints 9 significant digits ("%.9g") and the time with 6 decimals.
bool near(double a, double b, double relative) {
    return a == b || std::fabs(a - b) <= relative * std::max(std::fabs(a), std::fabs(b));
}

void checkDiagnostics(const CsvDiagnostics& d) {
    FUZZ_CHECK(d.messages.size() <= CsvDiagnostics::kMaxMessages);
    FUZZ_CHECK(d.messages.size() <= d.errorCount);
    FUZZ_CHECK(d.ok() == (d.errorCount == 0));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::istringstream in(text);
    const ImuCsvData d = readImuCsv(in);
    checkDiagnostics(d.diagnostics);
    FUZZ_CHECK(d.diagnostics.rowsRead == d.samples.size());
    std::ostringstream out;
    ImuCsvWriter writer(out);
    for (const ImuSample<double>& s : d.samples) {
        FUZZ_CHECK(std::isfinite(s.t) && s.gyro.allFinite() && s.accel.allFinite() &&
                   s.mag.allFinite());
        writer.write(s);
    }
    std::istringstream back(out.str());
    const ImuCsvData again = readImuCsv(back);
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(again.samples.size() == d.samples.size());
    for (std::size_t i = 0; i < d.samples.size(); ++i) {
        const ImuSample<double>& a = d.samples[i];
        const ImuSample<double>& b = again.samples[i];
        FUZZ_CHECK(std::fabs(a.t - b.t) <= 5e-7 + 1e-15 * std::fabs(a.t));
        FUZZ_CHECK(a.gyroValid == b.gyroValid && a.accelValid == b.accelValid &&
                   a.magValid == b.magValid);
        for (int k = 0; k < 3; ++k) {
            if (a.gyroValid) FUZZ_CHECK(near(a.gyro[k], b.gyro[k], 1e-8));
            if (a.accelValid) FUZZ_CHECK(near(a.accel[k], b.accel[k], 1e-8));
            if (a.magValid) FUZZ_CHECK(near(a.mag[k], b.mag[k], 1e-8));
        }
    }
    std::istringstream attitudeIn(text);
    const AttitudeCsvData att = readAttitudeCsv(attitudeIn);
    checkDiagnostics(att.diagnostics);
    for (const TimedAttitude& a : att.rows) {
        FUZZ_CHECK(std::isfinite(a.t) && a.q.allFinite());
        FUZZ_CHECK(std::fabs(a.q.norm() - 1) < 1e-9);
    }
    return 0;
}
