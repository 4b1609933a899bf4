#include "calibration/sphere_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace imu::calibration {

namespace {
constexpr double kPi = std::numbers::pi;
}

SphereCells::SphereCells(int cells) : cells_(std::max(cells, 3)) {
    const double n = cells_;
    const double cellArea = 4 * kPi / n;
    // Polar cap of one cell: 2 pi (1 - cos theta) = area.
    const double capColatitude = std::acos(1 - 2 / n);
    const double idealSide = std::sqrt(cellArea);
    const int collars =
        std::max(1, static_cast<int>(std::lround((kPi - 2 * capColatitude) / idealSide)));
    const double collarHeight = (kPi - 2 * capColatitude) / collars;

    zones_.push_back(Zone{1, 1 - 2 / n, 0, 1});
    int assigned = 1;
    double carried = 0;
    for (int i = 0; i < collars; ++i) {
        const double top = capColatitude + i * collarHeight;
        const double bottom = top + collarHeight;
        const double ideal = 2 * kPi * (std::cos(top) - std::cos(bottom)) / cellArea + carried;
        int count = std::max(1, static_cast<int>(std::lround(ideal)));
        if (i == collars - 1) count = cells_ - 1 - assigned;  // what is left above the south cap
        carried = ideal - count;
        const double zTop = 1 - 2.0 * assigned / n;
        const double zBottom = 1 - 2.0 * (assigned + count) / n;
        zones_.push_back(Zone{zTop, zBottom, assigned, count});
        assigned += count;
    }
    zones_.push_back(Zone{-1 + 2 / n, -1, assigned, 1});
}

int SphereCells::cellOf(const Eigen::Vector3d& direction) const {
    const double norm = direction.norm();
    if (!(norm > 0) || !direction.allFinite()) return 0;
    const double z = direction[2] / norm;
    for (const Zone& zone : zones_) {
        if (z < zone.zBottom && &zone != &zones_.back()) continue;
        double lon = std::atan2(direction[1], direction[0]);
        if (lon < 0) lon += 2 * kPi;
        const int sector = std::min(zone.count - 1, static_cast<int>(lon / (2 * kPi) * zone.count));
        return zone.firstCell + sector;
    }
    return cells_ - 1;
}

Eigen::Vector3d SphereCells::cellCenter(int cell) const {
    for (const Zone& zone : zones_) {
        if (cell < zone.firstCell || cell >= zone.firstCell + zone.count) continue;
        const double z = zone.count == 1 && zone.zTop == 1       ? 1.0
                         : zone.count == 1 && zone.zBottom == -1 ? -1.0
                                                                 : (zone.zTop + zone.zBottom) / 2;
        const double lon = (cell - zone.firstCell + 0.5) / zone.count * 2 * kPi;
        const double r = std::sqrt(std::max(0.0, 1 - z * z));
        return Eigen::Vector3d(r * std::cos(lon), r * std::sin(lon), z);
    }
    return Eigen::Vector3d::UnitZ();
}

const char* toString(BodyFace face) {
    switch (face) {
        case BodyFace::Nose:
            return "nose (+x)";
        case BodyFace::Tail:
            return "tail (-x)";
        case BodyFace::Right:
            return "right side (+y)";
        case BodyFace::Left:
            return "left side (-y)";
        case BodyFace::Bottom:
            return "bottom (+z)";
        case BodyFace::Top:
            return "top (-z)";
    }
    return "?";
}

Eigen::Vector3d faceAxis(BodyFace face) {
    switch (face) {
        case BodyFace::Nose:
            return Eigen::Vector3d::UnitX();
        case BodyFace::Tail:
            return -Eigen::Vector3d::UnitX();
        case BodyFace::Right:
            return Eigen::Vector3d::UnitY();
        case BodyFace::Left:
            return -Eigen::Vector3d::UnitY();
        case BodyFace::Bottom:
            return Eigen::Vector3d::UnitZ();
        case BodyFace::Top:
            return -Eigen::Vector3d::UnitZ();
    }
    return Eigen::Vector3d::UnitX();
}

std::string faceHint(BodyFace face, std::optional<double> inclinationRad) {
    // The field points to magnetic north and dips by the inclination (down in the north).
    std::string along = "along the field (magnetic north, tilted by the local dip)";
    if (inclinationRad) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "at magnetic north, %.0f deg %s the horizon",
                      std::abs(*inclinationRad) * 180 / kPi,
                      *inclinationRad >= 0 ? "below" : "above");
        along = buf;
    }
    const char* action = "";
    switch (face) {
        case BodyFace::Nose:
            action = "face north and pitch the nose down";
            break;
        case BodyFace::Tail:
            action = "face south and pitch the nose up (tail down)";
            break;
        case BodyFace::Right:
            action = "face west and roll the right side down";
            break;
        case BodyFace::Left:
            action = "face east and roll the left side down";
            break;
        case BodyFace::Bottom:
            action = "hold the board level, right way up, and turn it slowly";
            break;
        case BodyFace::Top:
            action = "turn the board upside down (top facing down) and turn it slowly";
            break;
    }
    return std::string(action) + ": point the " + toString(face) + " " + along;
}

CoverageReport computeCoverage(const std::vector<Eigen::Vector3d>& directions,
                               const CoverageSettings& settings,
                               std::optional<double> inclinationRad) {
    const SphereCells cells(settings.cells);
    CoverageReport report;
    report.cellCount = cells.cellCount();
    report.samplesPerCell.assign(static_cast<std::size_t>(report.cellCount), 0);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sumSq = Eigen::Vector3d::Zero();
    std::size_t n = 0;
    for (const auto& d : directions) {
        const double norm = d.norm();
        if (!(norm > 0) || !d.allFinite()) continue;
        ++report.samplesPerCell[static_cast<std::size_t>(cells.cellOf(d))];
        const Eigen::Vector3d u = d / norm;
        sum += u;
        sumSq += u.cwiseProduct(u);
        ++n;
    }
    for (int c : report.samplesPerCell) report.coveredCells += c >= settings.minSamplesPerCell;
    report.coveredFraction = static_cast<double>(report.coveredCells) / report.cellCount;
    if (n > 0) {
        const Eigen::Vector3d mean = sum / static_cast<double>(n);
        for (int i = 0; i < 3; ++i)
            report.axisSpread.spread[i] =
                std::sqrt(std::max(0.0, sumSq[i] / static_cast<double>(n) - mean[i] * mean[i]));
    }
    // Each cell belongs to the face whose axis is nearest its centre.
    int faceCells[6] = {0}, faceMissing[6] = {0};
    for (int c = 0; c < report.cellCount; ++c) {
        const Eigen::Vector3d center = cells.cellCenter(c);
        int best = 0;
        for (int f = 1; f < 6; ++f)
            if (center.dot(faceAxis(BodyFace(f))) > center.dot(faceAxis(BodyFace(best)))) best = f;
        ++faceCells[best];
        faceMissing[best] +=
            report.samplesPerCell[static_cast<std::size_t>(c)] < settings.minSamplesPerCell;
    }
    for (int f = 0; f < 6; ++f) {
        const double fraction = faceCells[f] > 0 ? double(faceMissing[f]) / faceCells[f] : 0;
        if (fraction > settings.faceMissingFraction)
            report.missing.push_back(
                {BodyFace(f), fraction, faceHint(BodyFace(f), inclinationRad)});
    }
    std::sort(report.missing.begin(), report.missing.end(),
              [](const MissingFace& a, const MissingFace& b) {
                  return a.missingFraction > b.missingFraction;
              });
    return report;
}

}  // namespace imu::calibration
