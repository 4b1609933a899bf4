#include "geo/cof.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace imu::geo {

namespace {

constexpr int kMaxSupportedDegree = 1000;
constexpr size_t kIdLength = 8;  // GeographicLib's fixed ID length
constexpr double kWmmValidityYears = 5;

bool parseDouble(const std::string& token, double& out) {
    char* end = nullptr;
    errno = 0;
    out = std::strtod(token.c_str(), &end);
    return !token.empty() && *end == '\0' && errno != ERANGE && std::isfinite(out);
}

bool parseInt(const std::string& token, int& out) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(token.c_str(), &end, 10);
    if (token.empty() || *end != '\0' || errno == ERANGE || v < -kMaxSupportedDegree ||
        v > kMaxSupportedDegree)
        return false;
    out = static_cast<int>(v);
    return true;
}

bool isEndMarker(const std::string& line) {
    return line.size() >= 8 && line.find_first_not_of('9') == std::string::npos;
}

std::vector<std::string> splitWhitespace(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> tokens;
    for (std::string t; in >> t;) tokens.push_back(t);
    return tokens;
}

std::string trimRight(std::string s) {
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
    return s;
}

struct Row {
    int n, m;
    double g, h, gDot, hDot;
    int line;
};

// "11/13/2024" -> "2024-11-13"; anything else is kept as it is.
std::string isoReleaseDate(const std::string& usDate) {
    int month = 0, day = 0, year = 0;
    char tail = 0;
    if (std::sscanf(usDate.c_str(), "%d/%d/%d%c", &month, &day, &year, &tail) == 3) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", year, month, day);
        return buf;
    }
    return usDate;
}

std::string modelId(const std::string& modelName) {
    std::string id;
    for (char c : modelName)
        if (std::isalnum(static_cast<unsigned char>(c)) && id.size() < kIdLength - 1)
            id += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    id.resize(kIdLength, 'A');
    return id;
}

std::string formatNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

void appendLittleEndian(std::string& out, std::uint64_t bits, int bytes) {
    for (int i = 0; i < bytes; ++i) out += static_cast<char>((bits >> (8 * i)) & 0xFF);
}

void appendInt32(std::string& out, std::int32_t v) {
    appendLittleEndian(out, static_cast<std::uint32_t>(v), 4);
}

void appendDouble(std::string& out, double v) {
    appendLittleEndian(out, std::bit_cast<std::uint64_t>(v), 8);
}

void appendCoefficientSet(std::string& out, const CofModel& model,
                          const std::vector<double>& cosine, const std::vector<double>& sine) {
    const int N = model.maxDegree;
    appendInt32(out, N);
    appendInt32(out, N);
    for (int m = 0; m <= N; ++m)
        for (int n = m; n <= N; ++n) appendDouble(out, cosine[model.index(n, m)]);
    for (int m = 1; m <= N; ++m)
        for (int n = m; n <= N; ++n) appendDouble(out, sine[model.index(n, m)]);
}

}  // namespace

Result<CofModel> parseCof(std::istream& in, const std::string& sourceName) {
    using R = Result<CofModel>;
    const auto fail = [&](int line, const std::string& what) {
        return R::failure(sourceName + ":" + std::to_string(line) + ": " + what);
    };
    CofModel model;
    std::vector<Row> rows;
    bool haveHeader = false, haveEnd = false;
    int lineNo = 0;
    for (std::string raw; std::getline(in, raw);) {
        ++lineNo;
        const std::string line = trimRight(raw);
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        if (isEndMarker(line)) {
            haveEnd = true;
            break;
        }
        const auto tokens = splitWhitespace(line);
        if (!haveHeader) {
            if (tokens.size() != 3 || !parseDouble(tokens[0], model.epoch) || model.epoch <= 0)
                return fail(lineNo, "expected the header 'epoch model-name release-date', got '" +
                                        line + "'");
            model.modelName = tokens[1];
            model.releaseDate = tokens[2];
            haveHeader = true;
            continue;
        }
        if (tokens.size() != 6)
            return fail(lineNo, "expected 6 fields 'n m g h gdot hdot', got " +
                                    std::to_string(tokens.size()) + ": '" + line + "'");
        Row row{};
        row.line = lineNo;
        if (!parseInt(tokens[0], row.n) || !parseInt(tokens[1], row.m))
            return fail(lineNo,
                        "degree/order '" + tokens[0] + " " + tokens[1] + "' are not whole numbers");
        if (row.n < 1 || row.m < 0 || row.m > row.n)
            return fail(lineNo, "degree n=" + tokens[0] + ", order m=" + tokens[1] +
                                    " out of range (need 1 <= n, 0 <= m <= n)");
        double* values[4] = {&row.g, &row.h, &row.gDot, &row.hDot};
        static const char* kNames[4] = {"g", "h", "gdot", "hdot"};
        for (int i = 0; i < 4; ++i)
            if (!parseDouble(tokens[2 + i], *values[i]))
                return fail(lineNo,
                            std::string(kNames[i]) + " '" + tokens[2 + i] + "' is not a number");
        if (row.m == 0 && (row.h != 0 || row.hDot != 0))
            return fail(lineNo, "h and hdot must be 0 for order m = 0");
        rows.push_back(row);
    }
    if (!haveHeader) return fail(lineNo, "empty file: no header line");
    if (rows.empty()) return fail(lineNo, "no coefficient rows");
    if (!haveEnd) return fail(lineNo, "no end marker (a line of 9s): the file may be truncated");

    for (const Row& r : rows) model.maxDegree = std::max(model.maxDegree, r.n);
    const int N = model.maxDegree;
    const size_t size = static_cast<size_t>((N + 1) * (N + 2) / 2);
    model.g.assign(size, 0.0);
    model.h.assign(size, 0.0);
    model.gDot.assign(size, 0.0);
    model.hDot.assign(size, 0.0);
    std::vector<int> seenAt(size, 0);
    for (const Row& r : rows) {
        const int k = model.index(r.n, r.m);
        if (seenAt[k])
            return fail(r.line, "duplicate coefficient n=" + std::to_string(r.n) +
                                    " m=" + std::to_string(r.m) + " (first on line " +
                                    std::to_string(seenAt[k]) + ")");
        seenAt[k] = r.line;
        model.g[k] = r.g;
        model.h[k] = r.h;
        model.gDot[k] = r.gDot;
        model.hDot[k] = r.hDot;
    }
    for (int n = 1; n <= N; ++n)
        for (int m = 0; m <= n; ++m)
            if (!seenAt[model.index(n, m)])
                return fail(lineNo, "missing coefficient n=" + std::to_string(n) +
                                        " m=" + std::to_string(m));
    return R::success(std::move(model));
}

Result<CofModel> readCofFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) return Result<CofModel>::failure("cannot open COF file '" + path + "'");
    return parseCof(in, path);
}

Result<GeographicLibModelFiles> toGeographicLib(const CofModel& model, const std::string& name) {
    using R = Result<GeographicLibModelFiles>;
    if (name.empty() || name.find_first_of("/\\ \t") != std::string::npos)
        return R::failure("model name '" + name + "' must be non-empty, without spaces or slashes");
    if (model.maxDegree < 1 ||
        model.g.size() != static_cast<size_t>((model.maxDegree + 1) * (model.maxDegree + 2) / 2) ||
        model.h.size() != model.g.size() || model.gDot.size() != model.g.size() ||
        model.hDot.size() != model.g.size())
        return R::failure("coefficient model is empty or inconsistent");
    const std::string id = modelId(model.modelName);
    std::string description = model.modelName;
    if (model.modelName.rfind("WMM-", 0) == 0)
        description = "World Magnetic Model " + model.modelName.substr(4);

    std::ostringstream meta;
    meta
        << "WMMF-2\n"
        << "# GeographicLib MagneticModel metadata, written by imustation wmm-convert from NOAA's\n"
        << "# " << model.modelName << " COF file. U.S. Government material, public domain\n"
        << "# (17 U.S.C. 105, 403). Coefficients: " << name << ".wmm.cof\n"
        << "Name " << name << "\n"
        << "Description " << description << "\n"
        << "URL https://www.ncei.noaa.gov/products/world-magnetic-model\n"
        << "Publisher National Oceanic and Atmospheric Administration\n"
        << "ReleaseDate " << isoReleaseDate(model.releaseDate) << "\n"
        << "DataVersion 1\n"
        << "Radius 6371200\n"
        << "NumModels 1\n"
        << "NumConstants 0\n"
        << "Epoch " << formatNumber(model.epoch) << "\n"
        << "DeltaEpoch " << formatNumber(kWmmValidityYears) << "\n"
        << "MinTime " << formatNumber(model.epoch) << "\n"
        << "MaxTime " << formatNumber(model.epoch + kWmmValidityYears) << "\n"
        << "MinHeight -1000\n"
        << "MaxHeight 850000\n"
        << "Normalization schmidt\n"
        << "ByteOrder little\n"
        << "ID " << id << "\n";

    GeographicLibModelFiles files;
    files.metadata = meta.str();
    files.coefficients = id;
    appendCoefficientSet(files.coefficients, model, model.g, model.h);
    appendCoefficientSet(files.coefficients, model, model.gDot, model.hDot);
    return R::success(std::move(files));
}

Result<std::vector<std::string>> writeGeographicLibModel(const CofModel& model,
                                                         const std::string& directory,
                                                         const std::string& name) {
    using R = Result<std::vector<std::string>>;
    auto files = toGeographicLib(model, name);
    if (!files) return R::failure(files.error());
    std::error_code ec;
    std::filesystem::create_directories(directory, ec);
    if (ec) return R::failure("cannot create folder '" + directory + "': " + ec.message());
    const std::string metaPath = (std::filesystem::path(directory) / (name + ".wmm")).string();
    const std::string cofPath = metaPath + ".cof";
    for (const auto& [path, contents] :
         {std::pair{metaPath, &files->metadata}, std::pair{cofPath, &files->coefficients}}) {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(contents->data(), static_cast<std::streamsize>(contents->size()));
        out.close();
        if (!out) return R::failure("cannot write '" + path + "'");
    }
    return R::success({metaPath, cofPath});
}

}  // namespace imu::geo
