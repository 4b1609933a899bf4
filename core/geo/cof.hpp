#pragma once
// NOAA COF coefficient files (WMM2025.COF) and their conversion to GeographicLib's MagneticModel
// format: NAME.wmm (text metadata) and NAME.wmm.cof (binary little-endian coefficients).
#include <istream>
#include <string>
#include <vector>

#include "geo/result.hpp"

namespace imu::geo {

struct CofModel {
    double epoch = 0;         // decimal year, e.g. 2025.0
    std::string modelName;    // e.g. "WMM-2025"
    std::string releaseDate;  // as in the file, e.g. "11/13/2024"
    int maxDegree = 0;        // N (= M) of the expansion
    // Indexed by cofIndex(n, m): g, h (nT) and their yearly rates (nT/yr). Degree 0 stays zero.
    std::vector<double> g, h, gDot, hDot;

    // Column-major (m outer, n inner) index used by GeographicLib: m*N - m*(m-1)/2 + n.
    int index(int n, int m) const { return m * maxDegree - m * (m - 1) / 2 + n; }
};

// Parses a COF file. Errors name the source and line: malformed numbers, n/m out of range,
// duplicate or missing (n, m), h != 0 for m = 0, missing header or end marker.
Result<CofModel> parseCof(std::istream& in, const std::string& sourceName);
Result<CofModel> readCofFile(const std::string& path);

struct GeographicLibModelFiles {
    std::string metadata;      // NAME.wmm contents
    std::string coefficients;  // NAME.wmm.cof contents (binary)
};

// Builds both files. `name` is the file stem (e.g. "wmm2025"); the 8-character ID is derived
// from the model name ("WMM-2025" -> "WMM2025A"). Deterministic: same input, same bytes.
Result<GeographicLibModelFiles> toGeographicLib(const CofModel& model, const std::string& name);

// Writes DIR/NAME.wmm and DIR/NAME.wmm.cof (creating DIR); returns the two paths.
Result<std::vector<std::string>> writeGeographicLibModel(const CofModel& model,
                                                         const std::string& directory,
                                                         const std::string& name);

}  // namespace imu::geo
