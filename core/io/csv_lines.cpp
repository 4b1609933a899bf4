#include "io/csv_lines.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace imu::io::detail {
namespace {

std::string trim(const std::string& s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return s.substr(b, e - b);
}

}  // namespace

bool nextCsvLine(std::istream& in, std::size_t& lineCounter, CsvLine& line) {
    std::string text;
    while (std::getline(in, text)) {
        ++lineCounter;
        const bool noNewline = in.eof();
        if (!text.empty() && text.back() == '\r') text.pop_back();
        const std::string t = trim(text);
        if (t.empty() || t[0] == '#') continue;
        line.number = lineCounter;
        line.endsWithoutNewline = noNewline;
        line.fields.clear();
        std::size_t start = 0;
        while (true) {
            const std::size_t comma = t.find(',', start);
            if (comma == std::string::npos) {
                line.fields.push_back(trim(t.substr(start)));
                break;
            }
            line.fields.push_back(trim(t.substr(start, comma - start)));
            start = comma + 1;
        }
        return true;
    }
    return false;
}

bool parseFiniteNumber(const std::string& text, double& value, std::string& why) {
    if (text.empty()) {
        why = "is empty";
        return false;
    }
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') {
        why = "'" + text + "' is not a number";
        return false;
    }
    if (!std::isfinite(v) || errno == ERANGE) {
        why = "'" + text + "' is not a finite number";
        return false;
    }
    value = v;
    return true;
}

bool looksNumeric(const std::string& text) {
    if (text.empty()) return false;
    char* end = nullptr;
    std::strtod(text.c_str(), &end);
    return end != text.c_str() && *end == '\0';
}

std::string lowercase(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace imu::io::detail

#include "io/imu_csv.hpp"

namespace imu::io::detail {

TableReader::TableReader(std::istream& in, std::vector<std::vector<std::string>> layouts)
    : in_(in), layouts_(std::move(layouts)) {}

std::string TableReader::layoutList() const {
    std::string s;
    for (std::size_t i = 0; i < layouts_.size(); ++i) {
        if (i) s += " or ";
        for (std::size_t j = 0; j < layouts_[i].size(); ++j) s += (j ? "," : "") + layouts_[i][j];
    }
    return s;
}

bool TableReader::readHeader(const CsvLine& line, CsvDiagnostics& diag) {
    std::vector<std::string> names = line.fields;
    if (names.size() > 1 && names.back().empty()) names.pop_back();  // trailing comma
    target_.clear();
    std::vector<bool> seen(layouts_[0].size(), false);
    for (const std::string& raw : names) {
        const std::string name = lowercase(raw);
        int index = -1;
        for (std::size_t i = 0; i < layouts_[0].size(); ++i)
            if (layouts_[0][i] == name) index = static_cast<int>(i);
        if (index < 0) {
            diag.add("line " + std::to_string(line.number) + ": unknown column '" + raw +
                     "' (expected " + layoutList() + ")");
            return false;
        }
        if (seen[index]) {
            diag.add("line " + std::to_string(line.number) + ": column '" + raw +
                     "' appears twice");
            return false;
        }
        seen[index] = true;
        target_.push_back(index);
    }
    for (std::size_t l = 0; l < layouts_.size(); ++l) {
        if (layouts_[l].size() != target_.size()) continue;
        bool all = true;
        for (const std::string& c : layouts_[l]) {
            bool found = false;
            for (int t : target_) found = found || layouts_[0][t] == c;
            all = all && found;
        }
        if (all) {
            layout_ = static_cast<int>(l);
            return true;
        }
    }
    diag.add("line " + std::to_string(line.number) +
             ": the header's columns are not a known layout (expected " + layoutList() + ")");
    return false;
}

bool TableReader::next(CsvDiagnostics& diag, std::vector<double>& values,
                       std::vector<bool>& present) {
    if (fatal_) return false;
    CsvLine line;
    while (nextCsvLine(in_, lineCounter_, line)) {
        const std::string where = "line " + std::to_string(line.number) + ": ";
        if (!started_) {
            started_ = true;
            if (!looksNumeric(line.fields[0])) {
                if (!readHeader(line, diag)) {
                    fatal_ = true;
                    return false;
                }
                continue;
            }
        }
        std::vector<std::string> fields = line.fields;
        if (layout_ < 0) {
            // An exact field count first; then one less for a trailing comma.
            std::size_t n = fields.size();
            for (std::size_t l = 0; l < layouts_.size(); ++l)
                if (layouts_[l].size() == n) layout_ = static_cast<int>(l);
            if (layout_ < 0 && n > 1 && fields.back().empty()) {
                --n;
                for (std::size_t l = 0; l < layouts_.size(); ++l)
                    if (layouts_[l].size() == n) layout_ = static_cast<int>(l);
            }
            if (layout_ < 0) {
                diag.add(where + "expected " + layoutList() + " but found " + std::to_string(n) +
                         " fields");
                continue;
            }
            target_.clear();
            for (const std::string& c : layouts_[layout_])
                for (std::size_t i = 0; i < layouts_[0].size(); ++i)
                    if (layouts_[0][i] == c) target_.push_back(static_cast<int>(i));
        }
        const std::size_t want = target_.size();
        if (fields.size() == want + 1 && fields.back().empty()) fields.pop_back();
        if (fields.size() != want) {
            if (line.endsWithoutNewline && fields.size() < want) {
                diag.add(where + "truncated last line (" + std::to_string(fields.size()) + " of " +
                         std::to_string(want) + " fields)");
            } else {
                diag.add(where + "expected " + std::to_string(want) + " fields, found " +
                         std::to_string(fields.size()));
            }
            continue;
        }
        values.assign(layouts_[0].size(), 0.0);
        present.assign(layouts_[0].size(), false);
        bool good = true;
        for (std::size_t i = 0; i < want && good; ++i) {
            const int c = target_[i];
            if (fields[i].empty()) continue;  // the caller decides whether empty is allowed
            std::string why;
            if (!parseFiniteNumber(fields[i], values[c], why)) {
                diag.add(where + "column '" + layouts_[0][c] + "': " + why +
                         (line.endsWithoutNewline ? " (truncated last line?)" : ""));
                good = false;
            }
            present[c] = true;
        }
        if (good) {
            rowLine_ = line.number;
            return true;
        }
    }
    return false;
}

}  // namespace imu::io::detail
