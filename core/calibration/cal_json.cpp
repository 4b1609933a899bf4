#include "calibration/cal_json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>

#include "calibration/hmc5883l_scale.hpp"
#include "math/units.hpp"

namespace imu::calibration {
namespace {

using Eigen::Vector3d;
constexpr int kMaxDepth = 32;

// ---- A small JSON value and parser (RFC 8259; numbers as double). ----

struct Json {
    enum class Kind { Null, Bool, Number, String, Array, Object };
    Kind kind = Kind::Null;
    bool boolean = false;
    double number = 0;
    std::string string;
    std::vector<Json> array;
    std::map<std::string, Json> object;

    const Json* find(const std::string& key) const {
        if (kind != Kind::Object) return nullptr;
        const auto it = object.find(key);
        return it == object.end() ? nullptr : &it->second;
    }
};

class Parser {
  public:
    explicit Parser(std::string_view text) : text_(text) {}

    bool parse(Json& out, std::string& error) {
        skipSpace();
        if (!value(out, 0)) {
            error = error_;
            return false;
        }
        skipSpace();
        if (pos_ != text_.size()) {
            fail("unexpected text after the JSON value");
            error = error_;
            return false;
        }
        return true;
    }

  private:
    bool fail(const std::string& what) {
        if (!error_.empty()) return false;
        std::size_t line = 1, column = 1;
        for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i) {
            if (text_[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        error_ = "line " + std::to_string(line) + " column " + std::to_string(column) + ": " + what;
        return false;
    }
    void skipSpace() {
        while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                       text_[pos_] == '\n' || text_[pos_] == '\r'))
            ++pos_;
    }
    bool literal(std::string_view word) {
        if (text_.substr(pos_, word.size()) != word) return false;
        pos_ += word.size();
        return true;
    }

    bool value(Json& out, int depth) {
        if (depth > kMaxDepth) return fail("nested deeper than " + std::to_string(kMaxDepth));
        if (pos_ >= text_.size()) return fail("unexpected end of input, expected a value");
        const char c = text_[pos_];
        if (c == '{') return object(out, depth);
        if (c == '[') return array(out, depth);
        if (c == '"') {
            out.kind = Json::Kind::String;
            return string(out.string);
        }
        if (c == '-' || (c >= '0' && c <= '9')) return number(out);
        if (literal("true")) {
            out.kind = Json::Kind::Bool;
            out.boolean = true;
            return true;
        }
        if (literal("false")) {
            out.kind = Json::Kind::Bool;
            return true;
        }
        if (literal("null")) return true;
        return fail(std::string("unexpected character '") + c + "', expected a value");
    }

    bool object(Json& out, int depth) {
        out.kind = Json::Kind::Object;
        ++pos_;
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == '}') {
            ++pos_;
            return true;
        }
        for (;;) {
            skipSpace();
            if (pos_ >= text_.size() || text_[pos_] != '"') return fail("expected a member name");
            std::string key;
            if (!string(key)) return false;
            skipSpace();
            if (pos_ >= text_.size() || text_[pos_] != ':') return fail("expected ':'");
            ++pos_;
            skipSpace();
            Json member;
            if (!value(member, depth + 1)) return false;
            if (out.object.count(key)) return fail("member \"" + key + "\" appears twice");
            out.object.emplace(std::move(key), std::move(member));
            skipSpace();
            if (pos_ < text_.size() && text_[pos_] == ',') {
                ++pos_;
                continue;
            }
            if (pos_ < text_.size() && text_[pos_] == '}') {
                ++pos_;
                return true;
            }
            return fail("expected ',' or '}' in an object");
        }
    }

    bool array(Json& out, int depth) {
        out.kind = Json::Kind::Array;
        ++pos_;
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == ']') {
            ++pos_;
            return true;
        }
        for (;;) {
            skipSpace();
            out.array.emplace_back();
            if (!value(out.array.back(), depth + 1)) return false;
            skipSpace();
            if (pos_ < text_.size() && text_[pos_] == ',') {
                ++pos_;
                continue;
            }
            if (pos_ < text_.size() && text_[pos_] == ']') {
                ++pos_;
                return true;
            }
            return fail("expected ',' or ']' in an array");
        }
    }

    static void appendUtf8(std::string& s, unsigned cp) {
        if (cp < 0x80) {
            s += char(cp);
        } else if (cp < 0x800) {
            s += char(0xC0 | (cp >> 6));
            s += char(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            s += char(0xE0 | (cp >> 12));
            s += char(0x80 | ((cp >> 6) & 0x3F));
            s += char(0x80 | (cp & 0x3F));
        } else {
            s += char(0xF0 | (cp >> 18));
            s += char(0x80 | ((cp >> 12) & 0x3F));
            s += char(0x80 | ((cp >> 6) & 0x3F));
            s += char(0x80 | (cp & 0x3F));
        }
    }

    bool hex4(unsigned& cp) {
        if (pos_ + 4 > text_.size()) return fail("truncated \\u escape");
        cp = 0;
        for (int i = 0; i < 4; ++i) {
            const char h = text_[pos_++];
            cp <<= 4;
            if (h >= '0' && h <= '9')
                cp |= unsigned(h - '0');
            else if (h >= 'a' && h <= 'f')
                cp |= unsigned(h - 'a' + 10);
            else if (h >= 'A' && h <= 'F')
                cp |= unsigned(h - 'A' + 10);
            else
                return fail("bad hex digit in a \\u escape");
        }
        return true;
    }

    bool string(std::string& out) {
        ++pos_;  // opening quote
        for (;;) {
            if (pos_ >= text_.size()) return fail("unterminated string");
            const char c = text_[pos_++];
            if (c == '"') return true;
            if (static_cast<unsigned char>(c) < 0x20) return fail("control character in a string");
            if (c != '\\') {
                out += c;
                continue;
            }
            if (pos_ >= text_.size()) return fail("unterminated escape");
            const char e = text_[pos_++];
            switch (e) {
                case '"':
                case '\\':
                case '/':
                    out += e;
                    break;
                case 'b':
                    out += '\b';
                    break;
                case 'f':
                    out += '\f';
                    break;
                case 'n':
                    out += '\n';
                    break;
                case 'r':
                    out += '\r';
                    break;
                case 't':
                    out += '\t';
                    break;
                case 'u': {
                    unsigned cp = 0;
                    if (!hex4(cp)) return false;
                    if (cp >= 0xD800 && cp < 0xDC00 && text_.substr(pos_, 2) == "\\u") {
                        pos_ += 2;
                        unsigned low = 0;
                        if (!hex4(low)) return false;
                        if (low >= 0xDC00 && low < 0xE000)
                            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                    }
                    appendUtf8(out, cp);
                    break;
                }
                default:
                    return fail(std::string("unknown escape '\\") + e + "'");
            }
        }
    }

    bool number(Json& out) {
        const std::size_t start = pos_;
        auto digits = [&] {
            const std::size_t from = pos_;
            while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') ++pos_;
            return pos_ > from;
        };
        if (text_[pos_] == '-') ++pos_;
        if (!digits()) return fail("expected digits in a number");
        if (pos_ < text_.size() && text_[pos_] == '.') {
            ++pos_;
            if (!digits()) return fail("expected digits after '.'");
        }
        if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
            ++pos_;
            if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
            if (!digits()) return fail("expected digits in an exponent");
        }
        const std::string token(text_.substr(start, pos_ - start));
        out.kind = Json::Kind::Number;
        out.number = std::strtod(token.c_str(), nullptr);
        if (!std::isfinite(out.number)) return fail("number out of range: " + token);
        return true;
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    std::string error_;
};

// ---- Writing ----

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (u < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", u);
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
}
std::string num(double v, const char* fmt = "%.10g") {
    if (!std::isfinite(v)) return "null";
    char buf[48];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}
std::string vec(const Vector3d& v) {
    return "[" + num(v[0]) + "," + num(v[1]) + "," + num(v[2]) + "]";
}
std::string mat(const Eigen::Matrix3d& m) {
    return "[" + vec(m.row(0).transpose()) + "," + vec(m.row(1).transpose()) + "," +
           vec(m.row(2).transpose()) + "]";
}
std::string quality(const QualitySummary& q) {
    std::string s = "{\"field_ut\":" + num(q.fieldMicroTesla) +
                    ",\"residual_rms_ut\":" + num(q.residualRmsMicroTesla) +
                    ",\"residual_rms_percent\":" + num(100 * q.residualRmsRelative);
    if (q.fieldDeviation) s += ",\"field_deviation_percent\":" + num(100 * *q.fieldDeviation);
    return s + ",\"predicted_heading_error_rms_deg\":" +
           num(units::radToDeg(q.predictedHeadingErrorRmsRad)) + "}";
}
std::string scaleBias(const ScaleBias& sb) {
    return "\"S\":" + vec(sb.scale) + ",\"B_ut\":" + vec(sb.offset);
}

QualitySummary summarizeQuality(const MagQuality& q) {
    return {q.fieldStrengthMicroTesla, q.residualRmsMicroTesla, q.residualRmsRelative,
            q.fieldDeviation, q.predictedHeadingError.rmsRad};
}

// ---- Reading: typed access with the path in every error ----

class Reader {
  public:
    std::string error;

    bool ok() const { return error.empty(); }

    const Json* member(const Json& obj, const std::string& path, const std::string& key,
                       bool required = true) {
        if (!ok()) return nullptr;
        if (obj.kind != Json::Kind::Object) {
            fail(path, "expected an object");
            return nullptr;
        }
        const Json* m = obj.find(key);
        if (m == nullptr && required) fail(path + "." + key, "missing");
        return m;
    }
    double number(const Json& obj, const std::string& path, const std::string& key) {
        const Json* m = member(obj, path, key);
        if (m == nullptr) return 0;
        if (m->kind == Json::Kind::Null) return NAN;
        if (m->kind != Json::Kind::Number) fail(path + "." + key, "expected a number");
        return m->number;
    }
    std::optional<double> optionalNumber(const Json& obj, const std::string& path,
                                         const std::string& key) {
        const Json* m = member(obj, path, key, false);
        if (m == nullptr || m->kind == Json::Kind::Null) return std::nullopt;
        if (m->kind != Json::Kind::Number) fail(path + "." + key, "expected a number");
        return m->number;
    }
    std::string string(const Json& obj, const std::string& path, const std::string& key) {
        const Json* m = member(obj, path, key);
        if (m == nullptr) return {};
        if (m->kind != Json::Kind::String) fail(path + "." + key, "expected a string");
        return m->string;
    }
    bool boolean(const Json& obj, const std::string& path, const std::string& key) {
        const Json* m = member(obj, path, key);
        if (m == nullptr) return false;
        if (m->kind != Json::Kind::Bool) fail(path + "." + key, "expected true or false");
        return m->boolean;
    }
    Vector3d vector(const Json& obj, const std::string& path, const std::string& key) {
        const Json* m = member(obj, path, key);
        return m ? vectorOf(*m, path + "." + key) : Vector3d::Zero();
    }
    Vector3d vectorOf(const Json& v, const std::string& path) {
        Vector3d out = Vector3d::Zero();
        if (v.kind != Json::Kind::Array || v.array.size() != 3) {
            fail(path, "expected an array of 3 numbers");
            return out;
        }
        for (int i = 0; i < 3; ++i) {
            const Json& e = v.array[static_cast<std::size_t>(i)];
            if (e.kind == Json::Kind::Null) {
                out[i] = NAN;
            } else if (e.kind == Json::Kind::Number) {
                out[i] = e.number;
            } else {
                fail(path + "[" + std::to_string(i) + "]", "expected a number");
            }
        }
        return out;
    }
    Eigen::Matrix3d matrix(const Json& obj, const std::string& path, const std::string& key) {
        Eigen::Matrix3d out = Eigen::Matrix3d::Identity();
        const Json* m = member(obj, path, key);
        if (m == nullptr) return out;
        if (m->kind != Json::Kind::Array || m->array.size() != 3) {
            fail(path + "." + key, "expected 3 rows of 3 numbers");
            return out;
        }
        for (int r = 0; r < 3; ++r)
            out.row(r) = vectorOf(m->array[static_cast<std::size_t>(r)],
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
        return q;
    }
    // A whole number in [0, max]; checked before the cast (1e300 is no size_t).
    std::size_t count(const Json& obj, const std::string& path, const std::string& key,
                      double max = kMaxExactCount) {
        const double v = number(obj, path, key);
        if (ok() && !(v >= 0 && v <= max && v == std::floor(v)))
            fail(path + "." + key, "expected a whole number from 0 to " + num(max));
        return ok() ? static_cast<std::size_t>(v) : 0;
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
            return {report.paper.scale, report.paper.offset};
        case ScaleBiasSource::PaperSymmetric:
            return {report.paperSymmetric.scale, report.paperSymmetric.offset};
        case ScaleBiasSource::Diagonal:
            return {report.diagonal.model.scale, report.diagonal.model.offset};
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
    s.coverageFraction = r.coverage.coveredFraction;
    s.coverageCells = r.coverage.cellCount;
    s.sampleThickness = r.sampleThickness;
    s.minMicroTesla = r.extremes.min;
    s.maxMicroTesla = r.extremes.max;
    s.paperValid = r.paper.valid;
    s.paper = chooseScaleBias(r, ScaleBiasSource::Paper);
    s.paperSymmetric = chooseScaleBias(r, ScaleBiasSource::PaperSymmetric);
    s.diagonal = chooseScaleBias(r, ScaleBiasSource::Diagonal);
    s.paperQuality = summarizeQuality(r.paperQuality);
    s.ellipsoidStatus = toString(r.ellipsoid.diagnostics.status);
    s.ellipsoidOffsetMicroTesla = r.ellipsoid.model.offset;
    s.ellipsoidSoftIron = r.ellipsoid.model.softIron;
    s.ellipsoidFieldMicroTesla = r.ellipsoid.model.fieldStrength;
    s.ellipsoidQuality = summarizeQuality(r.ellipsoidQuality);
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
    std::string s = "{\"format\":\"imustation-magcal\",\"version\":" + std::to_string(f.version);
    s += ",\"date\":" + jsonString(f.date);
    s += ",\"location\":";
    s += f.location ? "{\"lat_deg\":" + num(f.location->latDeg) +
                          ",\"lon_deg\":" + num(f.location->lonDeg) +
                          ",\"alt_m\":" + num(f.location->altM) + "}"
                    : "null";
    s += ",\"wmm\":";
    s += f.wmm ? "{\"field_ut\":" + num(f.wmm->totalMicroTesla) +
                     ",\"inclination_deg\":" + num(units::radToDeg(f.wmm->inclinationRad)) + "}"
               : "null";
    s += ",\"gain\":" + std::to_string(f.magGain);
    s += ",\n\"chosen\":{\"source\":" + jsonString(toString(f.chosenSource)) + "," +
         scaleBias(f.chosen) + "}";
    const CalibrationSummary& r = f.result;
    s += ",\n\"result\":{\"method\":" + jsonString(r.method) +
         ",\"verdict\":" + jsonString(r.verdict) + ",\"good\":" + (r.good ? "true" : "false") +
         ",\"issues\":[";
    for (std::size_t i = 0; i < r.issues.size(); ++i)
        s += std::string(i ? "," : "") + "{\"verdict\":" + jsonString(r.issues[i].verdict) +
             ",\"reason\":" + jsonString(r.issues[i].reason) +
             ",\"hint\":" + jsonString(r.issues[i].hint) + "}";
    s += "],\"samples\":{\"total\":" + std::to_string(r.totalSamples) +
         ",\"used\":" + std::to_string(r.usedSamples) +
         ",\"spikes\":" + std::to_string(r.spikeSamples) +
         ",\"overflow\":" + std::to_string(r.overflowSamples) + "}";
    s += ",\"coverage\":{\"percent\":" + num(100 * r.coverageFraction) +
         ",\"cells\":" + std::to_string(r.coverageCells) +
         ",\"sample_thickness\":" + num(r.sampleThickness) + "}";
    s += ",\n\"paper\":{\"max_ut\":" + vec(r.maxMicroTesla) +
         ",\"min_ut\":" + vec(r.minMicroTesla) + ",\"valid\":" + (r.paperValid ? "true" : "false") +
         "," + scaleBias(r.paper) + ",\"S_symmetric\":" + vec(r.paperSymmetric.scale) +
         ",\"B_symmetric_ut\":" + vec(r.paperSymmetric.offset) +
         ",\"quality\":" + quality(r.paperQuality) + "}";
    s += ",\n\"ellipsoid\":{\"status\":" + jsonString(r.ellipsoidStatus) +
         ",\"offset_ut\":" + vec(r.ellipsoidOffsetMicroTesla) +
         ",\"soft_iron\":" + mat(r.ellipsoidSoftIron) +
         ",\"field_ut\":" + num(r.ellipsoidFieldMicroTesla) +
         ",\"quality\":" + quality(r.ellipsoidQuality) + "}";
    s += ",\n\"diagonal\":{" + scaleBias(r.diagonal) + "}}";
    s += ",\n\"samples\":{\"columns\":[\"mx_ut\",\"my_ut\",\"mz_ut\",\"ax_ms2\",\"ay_ms2\","
         "\"az_ms2\"],\"data\":[";
    const MagCalInput& in = f.samples;
    const bool haveAccel = in.accel.size() == in.mag.size();
    for (std::size_t i = 0; i < in.mag.size(); ++i) {
        const bool valid = in.magValid.empty() || i >= in.magValid.size() || in.magValid[i];
        const Vector3d m = valid ? in.mag[i] : Vector3d::Constant(NAN);
        const Vector3d a = haveAccel ? in.accel[i] : Vector3d::Constant(NAN);
        s += std::string(i ? ",\n" : "\n") + "[" + num(m[0]) + "," + num(m[1]) + "," + num(m[2]) +
             "," + num(a[0], "%.7g") + "," + num(a[1], "%.7g") + "," + num(a[2], "%.7g") + "]";
    }
    return s + "]}}\n";
}

geo::Result<CalibrationFile> readCalibrationJson(std::string_view text) {
    using R = geo::Result<CalibrationFile>;
    Json root;
    std::string parseError;
    if (!Parser(text).parse(root, parseError)) return R::failure("not valid JSON: " + parseError);
    if (root.kind != Json::Kind::Object) return R::failure("$: expected an object");
    Reader rd;
    CalibrationFile f;
    const std::string format = rd.string(root, "$", "format");
    if (rd.ok() && format != "imustation-magcal")
        return R::failure("$.format: \"" + format +
                          "\" is not an imustation magnetometer calibration");
    const double version = rd.number(root, "$", "version");
    if (rd.ok() && version != 1)
        return R::failure("$.version: " + num(version) + " is not supported (this reads 1)");
    f.date = rd.string(root, "$", "date");
    if (const Json* loc = rd.member(root, "$", "location"); loc && loc->kind != Json::Kind::Null)
        f.location = CalibrationLocation{rd.number(*loc, "$.location", "lat_deg"),
                                         rd.number(*loc, "$.location", "lon_deg"),
                                         rd.number(*loc, "$.location", "alt_m")};
    if (const Json* w = rd.member(root, "$", "wmm"); w && w->kind != Json::Kind::Null)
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
            if (issues->kind != Json::Kind::Array) rd.fail(p + ".issues", "expected an array");
            for (std::size_t i = 0; rd.ok() && i < issues->array.size(); ++i) {
                const std::string ip = p + ".issues[" + std::to_string(i) + "]";
                const Json& e = issues->array[i];
                s.issues.push_back({rd.string(e, ip, "verdict"), rd.string(e, ip, "reason"),
                                    rd.string(e, ip, "hint")});
            }
        }
        if (const Json* n = rd.member(*r, p, "samples")) {
            s.totalSamples = rd.count(*n, p + ".samples", "total");
            s.usedSamples = rd.count(*n, p + ".samples", "used");
            s.spikeSamples = rd.count(*n, p + ".samples", "spikes");
            s.overflowSamples = rd.count(*n, p + ".samples", "overflow");
        }
        if (const Json* c = rd.member(*r, p, "coverage")) {
            s.coverageFraction = rd.number(*c, p + ".coverage", "percent") / 100;
            s.coverageCells = static_cast<int>(
                rd.count(*c, p + ".coverage", "cells", std::numeric_limits<int>::max()));
            s.sampleThickness = rd.number(*c, p + ".coverage", "sample_thickness");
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
            s.ellipsoidOffsetMicroTesla = rd.vector(*e, q, "offset_ut");
            s.ellipsoidSoftIron = rd.matrix(*e, q, "soft_iron");
            s.ellipsoidFieldMicroTesla = rd.number(*e, q, "field_ut");
            s.ellipsoidQuality = rd.quality(*e, q);
        }
        if (const Json* d = rd.member(*r, p, "diagonal"))
            s.diagonal = rd.scaleBias(*d, p + ".diagonal");
    }
    if (const Json* smp = rd.member(root, "$", "samples")) {
        const Json* data = rd.member(*smp, "$.samples", "data");
        if (data && data->kind != Json::Kind::Array) rd.fail("$.samples.data", "expected an array");
        bool anyAccel = false;
        for (std::size_t i = 0; rd.ok() && data && i < data->array.size(); ++i) {
            const Json& row = data->array[i];
            const std::string rp = "$.samples.data[" + std::to_string(i) + "]";
            if (row.kind != Json::Kind::Array || row.array.size() != 6) {
                rd.fail(rp, "expected [mx, my, mz, ax, ay, az] (numbers or null)");
                break;
            }
            double v[6];
            for (std::size_t k = 0; k < 6; ++k) {
                const Json& e = row.array[k];
                if (e.kind == Json::Kind::Number)
                    v[k] = e.number;
                else if (e.kind == Json::Kind::Null)
                    v[k] = NAN;
                else
                    rd.fail(rp + "[" + std::to_string(k) + "]", "expected a number or null");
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
