#pragma once
// Coverage of the sphere of field directions seen in the body frame (FRD), over equal-area cells,
// and what the user should do to fill the gaps, in body terms.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace imu::calibration {

// Equal-area partition of the unit sphere (zonal, after Leopardi's recursive zonal scheme): one
// polar cap at each pole, collars in between, each collar cut into equal longitude sectors.
// Every cell has exactly 4 pi / cellCount() steradians. The zones run along body z.
class SphereCells {
  public:
    explicit SphereCells(int cells = 100);
    int cellCount() const { return cells_; }
    int cellOf(const Eigen::Vector3d& direction) const;  // any non-zero vector
    Eigen::Vector3d cellCenter(int cell) const;          // unit vector

  private:
    struct Zone {
        double zTop;     // cos(colatitude) of the upper edge
        double zBottom;  // of the lower edge
        int firstCell;
        int count;
    };
    int cells_;
    std::vector<Zone> zones_;
};

// The six body faces (FRD), in the order +x (nose), -x (tail), +y (right), -y (left), +z (bottom),
// -z (top).
enum class BodyFace { Nose, Tail, Right, Left, Bottom, Top };
const char* toString(BodyFace face);
Eigen::Vector3d faceAxis(BodyFace face);

struct MissingFace {
    BodyFace face;
    double missingFraction;  // of the cells nearest this face
    std::string hint;        // e.g. "face north and pitch the nose down ..."
};

struct AxisSpread {
    double spread[3] = {0, 0, 0};  // std of the unit field direction along body x, y, z
};

struct CoverageReport {
    int cellCount = 0;
    int coveredCells = 0;
    double coveredFraction = 0;        // 0..1
    std::vector<int> samplesPerCell;   // per cell
    std::vector<MissingFace> missing;  // faces with a large share of uncovered cells, worst first
    AxisSpread axisSpread;
};

struct CoverageSettings {
    int cells = 100;                   // equal-area cells (>= 80)
    int minSamplesPerCell = 1;         // a cell counts as covered with this many samples
    double faceMissingFraction = 0.3;  // a face is reported missing above this share of its cells
};

// `directions`: calibrated field vectors (body frame); only their direction matters.
// `inclinationRad`: local dip when known, to say how far down to point.
CoverageReport computeCoverage(const std::vector<Eigen::Vector3d>& directions,
                               const CoverageSettings& settings = {},
                               std::optional<double> inclinationRad = std::nullopt);

// What to do so the field shows along `face` (e.g. "face north and pitch the nose down ~32 deg").
std::string faceHint(BodyFace face, std::optional<double> inclinationRad);

}  // namespace imu::calibration
