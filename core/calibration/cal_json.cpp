#include "calibration/cal_json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "calibration/hmc5883l_scale.hpp"
#include "math/units.hpp"
#include "sensors/gy85.hpp"

namespace imu::calibration {
namespace {

using Eigen::Vector3d;
using Json = nlohmann::ordered_json;
constexpr int kMaxDepth = 32;

// ---- Writing ----

// The file keeps the precision it always had: 10 significant digits (7 for the accelerometer).
// The value is rounded before nlohmann writes it, so its shortest round-trip form has no more
// digits than that (no 0.30000000000000004). Non-finite values are null.
Json num(double v, int digits = 10) {
    if (!std::isfinite(v)) return nullptr;
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return std::strtod(buf, nullptr);
}
Json vec(const Vector3d& v, int digits = 10) {
    return Json::array({num(v[0], digits), num(v[1], digits), num(v[2], digits)});
}
Json mat(const Eigen::Matrix3d& m) {
    return Json::array(
        {vec(m.row(0).transpose()), vec(m.row(1).transpose()), vec(m.row(2).transpose())});
}
Json quality(const QualitySummary& q) {
    Json j = {{"field_ut", num(q.fieldMicroTesla)},
              {"residual_rms_ut", num(q.residualRmsMicroTesla)},
              {"residual_rms_percent", num(100 * q.residualRmsRelative)}};
    if (q.fieldDeviation) j["field_deviation_percent"] = num(100 * *q.fieldDeviation);
    j["predicted_heading_error_rms_deg"] = num(units::radToDeg(q.predictedHeadingErrorRmsRad));
    j["predicted_heading_error_max_deg"] = num(units::radToDeg(q.predictedHeadingErrorMaxRad));
    j["inclination_used_deg"] = num(units::radToDeg(q.inclinationUsedRad));
    if (q.dip)
        j["dip"] = {{"median_deg", num(units::radToDeg(q.dip->medianRad))},
                    {"spread_deg", num(units::radToDeg(q.dip->spreadRad))},
                    {"samples", q.dip->samples}};
    return j;
}
void putScaleBias(Json& j, const ScaleBias& sb, const char* sKey = "S", const char* bKey = "B_ut") {
    j[sKey] = vec(sb.scale);
    j[bKey] = vec(sb.offset);
}

QualitySummary summarizeQuality(const MagQuality& q) {
    return {q.fieldStrengthMicroTesla,      q.residualRmsMicroTesla,
            q.residualRmsRelative,          q.fieldDeviation,
            q.predictedHeadingError.rmsRad, q.predictedHeadingError.maxAbsRad,
            q.inclinationUsedRad,           q.dip};
}

// ---- Parsing: nlohmann's parser, plus the two checks it does not make (a member named twice, a
// nesting deeper than kMaxDepth). Its exceptions end at readCalibrationJson. ----

struct ParseProblem {
    std::string what;
};

Json parseStrict(std::string_view text) {
    std::vector<std::set<std::string>> names;  // member names of each open object
    const Json::parser_callback_t check = [&](int depth, Json::parse_event_t event, Json& parsed) {
        using E = Json::parse_event_t;
        if ((event == E::object_start || event == E::array_start) && depth >= kMaxDepth)
            throw ParseProblem{"nested deeper than " + std::to_string(kMaxDepth)};
        if (event == E::object_start) names.emplace_back();
        if (event == E::object_end && !names.empty()) names.pop_back();
        if (event == E::key && !names.empty() && parsed.is_string() &&
            !names.back().insert(parsed.get<std::string>()).second)
            throw ParseProblem{"member \"" + parsed.get<std::string>() + "\" appears twice"};
        return true;
    };
    return Json::parse(text.begin(), text.end(), check);
}

// "[json.exception.parse_error.101] parse error at line 1, column 8: syntax error while parsing
// value - invalid literal; last read: '1}x'; expected end of input" ->
// "line 1 column 8: unexpected text after the JSON value".
std::string describeParseError(const std::string& what) {
    std::string s = what;
    if (const auto at = s.find("line "); at != std::string::npos)
        s = s.substr(at);
    else if (const auto tag = s.find("] "); s.starts_with("[") && tag != std::string::npos)
        s = s.substr(tag + 2);
    if (const auto comma = s.find(", column "); comma != std::string::npos) s.erase(comma, 1);
    if (s.find("; expected end of input") != std::string::npos) {
        const auto colon = s.find(": ");
        s = (colon == std::string::npos ? std::string() : s.substr(0, colon + 2)) +
            "unexpected text after the JSON value";
    }
    return s;
}

// ---- Reading: typed access with the path in every error ----

class Reader {
  public:
    std::string error;

    bool ok() const { return error.empty(); }

    const Json* member(const Json& obj, const std::string& path, const std::string& key,
                       bool required = true) {
        if (!ok()) return nullptr;
        if (!obj.is_object()) {
            fail(path, "expected an object");
            return nullptr;
        }
        const auto it = obj.find(key);
        if (it == obj.end()) {
            if (required) fail(path + "." + key, "missing");
            return nullptr;
        }
        return &*it;
    }
    double numberOf(const Json& v, const std::string& path) {
        if (v.is_null()) return NAN;
        if (!v.is_number()) {
            fail(path, "expected a number");
            return 0;
        }
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(path, "number out of range");
        return d;
    }
    double number(const Json& obj, const std::string& path, const std::string& key) {
        const Json* m = member(obj, path, key);
        return m ? numberOf(*m, path + "." + key) : 0;
    }
    std::optional<double> optionalNumber(const Json& obj, const std::string& path,
                                         const std::string& key) {
        const Json* m = member(obj, path, key, false);
        if (m == nullptr || m->is_null()) return std::nullopt;
        return numberOf(*m, path + "." + key);
    }
    std::string string(const Json& obj, const std::string& path, const std::string& key,
                       bool required = true) {
        const Json* m = member(obj, path, key, required);
        if (m == nullptr) return {};
        if (!m->is_string()) {
            fail(path + "." + key, "expected a string");
            return {};
        }
        return m->get<std::string>();
    }
    bool boolean(const Json& obj, const std::string& path, const std::string& key) {
        const Json* m = member(obj, path, key);
        if (m == nullptr) return false;
        if (!m->is_boolean()) {
            fail(path + "." + key, "expected true or false");
            return false;
        }
        return m->get<bool>();
    }
    Vector3d vector(const Json& obj, const std::string& path, const std::string& key) {
        const Json* m = member(obj, path, key);
        return m ? vectorOf(*m, path + "." + key) : Vector3d::Zero();
    }
    Vector3d vectorOf(const Json& v, const std::string& path) {
        Vector3d out = Vector3d::Zero();
        if (!v.is_array() || v.size() != 3) {
            fail(path, "expected an array of 3 numbers");
            return out;
        }
        for (int i = 0; i < 3; ++i)
            out[i] = numberOf(v[static_cast<std::size_t>(i)], path + "[" + std::to_string(i) + "]");
        return out;
    }
    Eigen::Matrix3d matrix(const Json& obj, const std::string& path, const std::string& key) {
        Eigen::Matrix3d out = Eigen::Matrix3d::Identity();
        const Json* m = member(obj, path, key);
        if (m == nullptr) return out;
        if (!m->is_array() || m->size() != 3) {
            fail(path + "." + key, "expected 3 rows of 3 numbers");
            return out;
        }
        for (int r = 0; r < 3; ++r)
            out.row(r) = vectorOf((*m)[static_cast<std::size_t>(r)],
                                  path + "." + key + "[" + std::to_string(r) + "]")
                             .transpose();
        return out;
    }
    ScaleBias scaleBias(const Json& obj, const std::string& path, const char* sKey = "S",
                        const char* bKey = "B_ut") {
        ScaleBias sb;
        sb.scale = vector(obj, path, sKey);
        sb.offset = vector(obj, path, bKey);
        return sb;
    }
    QualitySummary quality(const Json& obj, const std::string& path) {
        QualitySummary q;
        const Json* m = member(obj, path, "quality");
        if (m == nullptr) return q;
        const std::string p = path + ".quality";
        q.fieldMicroTesla = number(*m, p, "field_ut");
        q.residualRmsMicroTesla = number(*m, p, "residual_rms_ut");
        q.residualRmsRelative = number(*m, p, "residual_rms_percent") / 100;
        if (auto d = optionalNumber(*m, p, "field_deviation_percent")) q.fieldDeviation = *d / 100;
        q.predictedHeadingErrorRmsRad =
            number(*m, p, "predicted_heading_error_rms_deg") / units::kDegPerRad;
        q.predictedHeadingErrorMaxRad =
            optionalNumber(*m, p, "predicted_heading_error_max_deg").value_or(0) /
            units::kDegPerRad;
        q.inclinationUsedRad =
            optionalNumber(*m, p, "inclination_used_deg").value_or(0) / units::kDegPerRad;
        if (const Json* d = member(*m, p, "dip", false); d && !d->is_null()) {
            DipCheck dip;
            dip.medianRad = number(*d, p + ".dip", "median_deg") / units::kDegPerRad;
            dip.spreadRad = number(*d, p + ".dip", "spread_deg") / units::kDegPerRad;
            dip.samples = count(*d, p + ".dip", "samples");
            q.dip = dip;
        }
        return q;
    }
    // A whole number in [0, max]; checked before the cast (1e300 is no size_t).
    std::size_t count(const Json& obj, const std::string& path, const std::string& key,
                      double max = kMaxExactCount) {
        const double v = number(obj, path, key);
        if (ok() && !(v >= 0 && v <= max && v == std::floor(v))) {
            char limit[32];
            std::snprintf(limit, sizeof limit, "%.10g", max);
            fail(path + "." + key, std::string("expected a whole number from 0 to ") + limit);
        }
        return ok() ? static_cast<std::size_t>(v) : 0;
    }
    std::size_t optionalCount(const Json& obj, const std::string& path, const std::string& key,
                              double max = kMaxExactCount) {
        return member(obj, path, key, false) ? count(obj, path, key, max) : 0;
    }
    static constexpr double kMaxExactCount = 9007199254740992.0;  // 2^53: exact in a double
    void fail(const std::string& path, const std::string& what) {
        if (error.empty()) error = path + ": " + what;
    }
};

}  // namespace

const char* toString(ScaleBiasSource source) {
    switch (source) {
        case ScaleBiasSource::Paper:
            return "paper";
        case ScaleBiasSource::PaperSymmetric:
            return "paper-symmetric";
        case ScaleBiasSource::Diagonal:
            return "diagonal";
    }
    return "?";
}

std::optional<ScaleBiasSource> parseScaleBiasSource(std::string_view name) {
    for (ScaleBiasSource s :
         {ScaleBiasSource::Paper, ScaleBiasSource::PaperSymmetric, ScaleBiasSource::Diagonal})
        if (name == toString(s)) return s;
    return std::nullopt;
}

ScaleBias chooseScaleBias(const MagCalReport& report, ScaleBiasSource source) {
    switch (source) {
        case ScaleBiasSource::Paper:
            return report.paper;
        case ScaleBiasSource::PaperSymmetric:
            return report.paperSymmetric;
        case ScaleBiasSource::Diagonal:
            return report.diagonal.model;
    }
    return {};
}

CalibrationSummary summarize(const MagCalReport& r) {
    CalibrationSummary s;
    s.method = toString(r.method);
    s.verdict = toString(r.verdict);
    s.good = r.good();
    for (const MagIssue& i : r.issues) s.issues.push_back({toString(i.verdict), i.reason, i.hint});
    s.totalSamples = r.totalSamples;
    s.usedSamples = r.usedSamples;
    s.spikeSamples = r.spikeSamples;
    s.overflowSamples = r.overflowSamples;
    s.nonFiniteSamples = r.nonFiniteSamples;
    s.coverageFraction = r.coverage.coveredFraction;
    s.coverageCells = r.coverage.cellCount;
    s.sampleThickness = r.sampleThickness;
    for (const MissingFace& m : r.coverage.missing)
        s.missingFaces.push_back({toString(m.face), m.missingFraction, m.hint});
    s.minMicroTesla = r.extremes.min;
    s.maxMicroTesla = r.extremes.max;
    s.paperValid = r.paperValid;
    s.paper = chooseScaleBias(r, ScaleBiasSource::Paper);
    s.paperSymmetric = chooseScaleBias(r, ScaleBiasSource::PaperSymmetric);
    s.diagonal = chooseScaleBias(r, ScaleBiasSource::Diagonal);
    s.paperQuality = summarizeQuality(r.paperQuality);
    s.ellipsoidStatus = toString(r.ellipsoid.diagnostics.status);
    s.ellipsoidMessage = r.ellipsoid.diagnostics.message;
    s.ellipsoidIterations = r.ellipsoid.diagnostics.iterations;
    s.ellipsoidInliers = r.ellipsoid.diagnostics.inliers;
    s.ellipsoidOutliers = r.ellipsoid.diagnostics.outliers;
    s.ellipsoidOffsetMicroTesla = r.ellipsoid.model.offset;
    s.ellipsoidSoftIron = r.ellipsoid.model.softIron;
    s.ellipsoidFieldMicroTesla = r.ellipsoid.model.fieldStrength;
    s.ellipsoidQuality = summarizeQuality(r.ellipsoidQuality);
    s.diagonalStatus = toString(r.diagonal.diagnostics.status);
    s.diagonalHeadingCostRmsRad = r.diagonalCost.rmsRad;
    s.diagonalHeadingCostMaxRad = r.diagonalCost.maxAbsRad;
    return s;
}

CalibrationFile makeCalibrationFile(const MagCalReport& report, const MagCalInput& samples,
                                    ScaleBiasSource chosen) {
    CalibrationFile f;
    f.wmm = samples.expected;
    f.chosenSource = chosen;
    f.chosen = chooseScaleBias(report, chosen);
    f.result = summarize(report);
    f.samples = samples;
    return f;
}

std::string writeCalibrationJson(const CalibrationFile& f) {
    Json j = {{"format", "imustation-magcal"}, {"version", f.version}, {"date", f.date}};
    j["location"] = f.location ? Json{{"lat_deg", num(f.location->latDeg)},
                                      {"lon_deg", num(f.location->lonDeg)},
                                      {"alt_m", num(f.location->altM)}}
                               : Json(nullptr);
    j["wmm"] = f.wmm ? Json{{"field_ut", num(f.wmm->totalMicroTesla)},
                            {"inclination_deg", num(units::radToDeg(f.wmm->inclinationRad))}}
                     : Json(nullptr);
    j["gain"] = f.magGain;
    Json chosen = {{"source", toString(f.chosenSource)}};
    putScaleBias(chosen, f.chosen);
    j["chosen"] = std::move(chosen);

    const CalibrationSummary& r = f.result;
    Json result = {{"method", r.method}, {"verdict", r.verdict}, {"good", r.good}};
    Json issues = Json::array();
    for (const IssueSummary& i : r.issues)
        issues.push_back({{"verdict", i.verdict}, {"reason", i.reason}, {"hint", i.hint}});
    result["issues"] = std::move(issues);
    result["samples"] = {{"total", r.totalSamples},          {"used", r.usedSamples},
                         {"spikes", r.spikeSamples},         {"overflow", r.overflowSamples},
                         {"non_finite", r.nonFiniteSamples}, {"bad_rows", r.badRows}};
    Json missing = Json::array();
    for (const MissingFaceSummary& m : r.missingFaces)
        missing.push_back({{"face", m.face},
                           {"missing_percent", num(100 * m.missingFraction)},
                           {"hint", m.hint}});
    result["coverage"] = {{"percent", num(100 * r.coverageFraction)},
                          {"cells", r.coverageCells},
                          {"sample_thickness", num(r.sampleThickness)},
                          {"missing", std::move(missing)}};
    Json paper = {{"max_ut", vec(r.maxMicroTesla)},
                  {"min_ut", vec(r.minMicroTesla)},
                  {"valid", r.paperValid}};
    putScaleBias(paper, r.paper);
    putScaleBias(paper, r.paperSymmetric, "S_symmetric", "B_symmetric_ut");
    paper["quality"] = quality(r.paperQuality);
    result["paper"] = std::move(paper);
    result["ellipsoid"] = {
        {"status", r.ellipsoidStatus},           {"message", r.ellipsoidMessage},
        {"iterations", r.ellipsoidIterations},   {"inliers", r.ellipsoidInliers},
        {"outliers", r.ellipsoidOutliers},       {"offset_ut", vec(r.ellipsoidOffsetMicroTesla)},
        {"soft_iron", mat(r.ellipsoidSoftIron)}, {"field_ut", num(r.ellipsoidFieldMicroTesla)},
        {"quality", quality(r.ellipsoidQuality)}};
    Json diagonal = {{"status", r.diagonalStatus}};
    putScaleBias(diagonal, r.diagonal);
    diagonal["heading_cost_rms_deg"] = num(units::radToDeg(r.diagonalHeadingCostRmsRad));
    diagonal["heading_cost_max_deg"] = num(units::radToDeg(r.diagonalHeadingCostMaxRad));
    result["diagonal"] = std::move(diagonal);
    j["result"] = std::move(result);

    Json data = Json::array();
    const MagCalInput& in = f.samples;
    const bool haveAccel = in.accel.size() == in.mag.size();
    for (std::size_t i = 0; i < in.mag.size(); ++i) {
        const bool valid = in.magValid.empty() || i >= in.magValid.size() || in.magValid[i];
        const Vector3d m = valid ? in.mag[i] : Vector3d::Constant(NAN);
        const Vector3d a = haveAccel ? in.accel[i] : Vector3d::Constant(NAN);
        data.push_back({num(m[0]), num(m[1]), num(m[2]), num(a[0], 7), num(a[1], 7), num(a[2], 7)});
    }
    j["samples"] = {{"columns", {"mx_ut", "my_ut", "mz_ut", "ax_ms2", "ay_ms2", "az_ms2"}},
                    {"data", std::move(data)}};
    // Strings come from the program or from a file nlohmann already checked; an invalid UTF-8
    // byte is still written as U+FFFD rather than thrown.
    return j.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

geo::Result<CalibrationFile> readCalibrationJson(std::string_view text) {
    using R = geo::Result<CalibrationFile>;
    Json root;
    try {
        root = parseStrict(text);
    } catch (const ParseProblem& e) {
        return R::failure("not valid JSON: " + e.what);
    } catch (const Json::parse_error& e) {
        return R::failure("not valid JSON: " + describeParseError(e.what()));
    } catch (const Json::exception& e) {  // out_of_range.406: a number too large for a double
        return R::failure("not valid JSON: " + describeParseError(e.what()));
    }
    if (!root.is_object()) return R::failure("$: expected an object");
    Reader rd;
    CalibrationFile f;
    const std::string format = rd.string(root, "$", "format");
    if (rd.ok() && format != "imustation-magcal")
        return R::failure("$.format: \"" + format +
                          "\" is not an imustation magnetometer calibration");
    const double version = rd.number(root, "$", "version");
    if (rd.ok() && version != 1) {
        char v[32];
        std::snprintf(v, sizeof v, "%.10g", version);
        return R::failure(std::string("$.version: ") + v + " is not supported (this reads 1)");
    }
    f.date = rd.string(root, "$", "date");
    if (const Json* loc = rd.member(root, "$", "location"); loc && !loc->is_null())
        f.location = CalibrationLocation{rd.number(*loc, "$.location", "lat_deg"),
                                         rd.number(*loc, "$.location", "lon_deg"),
                                         rd.number(*loc, "$.location", "alt_m")};
    if (const Json* w = rd.member(root, "$", "wmm"); w && !w->is_null())
        f.wmm = ExpectedField{rd.number(*w, "$.wmm", "field_ut"),
                              rd.number(*w, "$.wmm", "inclination_deg") / units::kDegPerRad};
    f.magGain = static_cast<int>(rd.count(root, "$", "gain", gy85::hmc5883l::kGainCount - 1));
    if (const Json* c = rd.member(root, "$", "chosen")) {
        const std::string source = rd.string(*c, "$.chosen", "source");
        if (rd.ok()) {
            if (auto s = parseScaleBiasSource(source))
                f.chosenSource = *s;
            else
                rd.fail("$.chosen.source",
                        "\"" + source + "\": use paper, paper-symmetric or diagonal");
        }
        f.chosen = rd.scaleBias(*c, "$.chosen");
        if (rd.ok() && !(f.chosen.scale.allFinite() && f.chosen.offset.allFinite()))
            rd.fail("$.chosen", "S and B must be finite numbers");
    }
    if (const Json* r = rd.member(root, "$", "result")) {
        const std::string p = "$.result";
        CalibrationSummary& s = f.result;
        s.method = rd.string(*r, p, "method");
        s.verdict = rd.string(*r, p, "verdict");
        s.good = rd.boolean(*r, p, "good");
        if (const Json* issues = rd.member(*r, p, "issues")) {
            if (!issues->is_array()) rd.fail(p + ".issues", "expected an array");
            for (std::size_t i = 0; rd.ok() && i < issues->size(); ++i) {
                const std::string ip = p + ".issues[" + std::to_string(i) + "]";
                const Json& e = (*issues)[i];
                s.issues.push_back({rd.string(e, ip, "verdict"), rd.string(e, ip, "reason"),
                                    rd.string(e, ip, "hint")});
            }
        }
        if (const Json* n = rd.member(*r, p, "samples")) {
            const std::string q = p + ".samples";
            s.totalSamples = rd.count(*n, q, "total");
            s.usedSamples = rd.count(*n, q, "used");
            s.spikeSamples = rd.count(*n, q, "spikes");
            s.overflowSamples = rd.count(*n, q, "overflow");
            s.nonFiniteSamples = rd.optionalCount(*n, q, "non_finite");
            s.badRows = rd.optionalCount(*n, q, "bad_rows");
        }
        if (const Json* c = rd.member(*r, p, "coverage")) {
            const std::string q = p + ".coverage";
            s.coverageFraction = rd.number(*c, q, "percent") / 100;
            s.coverageCells =
                static_cast<int>(rd.count(*c, q, "cells", std::numeric_limits<int>::max()));
            s.sampleThickness = rd.number(*c, q, "sample_thickness");
            if (const Json* m = rd.member(*c, q, "missing", false)) {
                if (!m->is_array()) rd.fail(q + ".missing", "expected an array");
                for (std::size_t i = 0; rd.ok() && i < m->size(); ++i) {
                    const std::string mp = q + ".missing[" + std::to_string(i) + "]";
                    const Json& e = (*m)[i];
                    s.missingFaces.push_back({rd.string(e, mp, "face"),
                                              rd.number(e, mp, "missing_percent") / 100,
                                              rd.string(e, mp, "hint")});
                }
            }
        }
        if (const Json* pp = rd.member(*r, p, "paper")) {
            const std::string q = p + ".paper";
            s.maxMicroTesla = rd.vector(*pp, q, "max_ut");
            s.minMicroTesla = rd.vector(*pp, q, "min_ut");
            s.paperValid = rd.boolean(*pp, q, "valid");
            s.paper = rd.scaleBias(*pp, q);
            s.paperSymmetric = rd.scaleBias(*pp, q, "S_symmetric", "B_symmetric_ut");
            s.paperQuality = rd.quality(*pp, q);
        }
        if (const Json* e = rd.member(*r, p, "ellipsoid")) {
            const std::string q = p + ".ellipsoid";
            s.ellipsoidStatus = rd.string(*e, q, "status");
            s.ellipsoidMessage = rd.string(*e, q, "message", false);
            s.ellipsoidIterations = static_cast<int>(
                rd.optionalCount(*e, q, "iterations", std::numeric_limits<int>::max()));
            s.ellipsoidInliers = rd.optionalCount(*e, q, "inliers");
            s.ellipsoidOutliers = rd.optionalCount(*e, q, "outliers");
            s.ellipsoidOffsetMicroTesla = rd.vector(*e, q, "offset_ut");
            s.ellipsoidSoftIron = rd.matrix(*e, q, "soft_iron");
            s.ellipsoidFieldMicroTesla = rd.number(*e, q, "field_ut");
            s.ellipsoidQuality = rd.quality(*e, q);
        }
        if (const Json* d = rd.member(*r, p, "diagonal")) {
            const std::string q = p + ".diagonal";
            s.diagonalStatus = rd.string(*d, q, "status", false);
            s.diagonal = rd.scaleBias(*d, q);
            s.diagonalHeadingCostRmsRad =
                rd.optionalNumber(*d, q, "heading_cost_rms_deg").value_or(0) / units::kDegPerRad;
            s.diagonalHeadingCostMaxRad =
                rd.optionalNumber(*d, q, "heading_cost_max_deg").value_or(0) / units::kDegPerRad;
        }
    }
    if (const Json* smp = rd.member(root, "$", "samples")) {
        const Json* data = rd.member(*smp, "$.samples", "data");
        if (data && !data->is_array()) rd.fail("$.samples.data", "expected an array");
        bool anyAccel = false;
        for (std::size_t i = 0; rd.ok() && data && i < data->size(); ++i) {
            const Json& row = (*data)[i];
            const std::string rp = "$.samples.data[" + std::to_string(i) + "]";
            if (!row.is_array() || row.size() != 6) {
                rd.fail(rp, "expected [mx, my, mz, ax, ay, az] (numbers or null)");
                break;
            }
            double v[6];
            for (std::size_t k = 0; k < 6; ++k) {
                const Json& e = row[k];
                if (!e.is_number() && !e.is_null())
                    rd.fail(rp + "[" + std::to_string(k) + "]", "expected a number or null");
                v[k] = rd.ok() ? rd.numberOf(e, rp + "[" + std::to_string(k) + "]") : 0;
            }
            if (!rd.ok()) break;
            const Vector3d m(v[0], v[1], v[2]), a(v[3], v[4], v[5]);
            f.samples.mag.push_back(m);
            f.samples.magValid.push_back(m.allFinite());
            f.samples.accel.push_back(a);
            anyAccel = anyAccel || a.allFinite();
        }
        if (!anyAccel) f.samples.accel.clear();
    }
    if (!rd.ok()) return R::failure(rd.error);
    f.samples.expected = f.wmm;
    return R::success(std::move(f));
}

geo::Result<CalibrationFile> readCalibrationJsonFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return geo::Result<CalibrationFile>::failure(path + ": cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    auto r = readCalibrationJson(text.str());
    if (!r) return geo::Result<CalibrationFile>::failure(path + ": " + r.error());
    return r;
}

bool writeCalibrationJsonFile(const CalibrationFile& file, const std::string& path,
                              std::string* error) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (out) out << writeCalibrationJson(file);
    if (!out) {
        if (error) *error = path + ": cannot write";
        return false;
    }
    return true;
}

}  // namespace imu::calibration
