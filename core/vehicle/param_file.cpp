#include "vehicle/param_file.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace imu::vehicle {

bool saveParameterFile(const std::string& path, const std::vector<ParameterFileEntry>& entries,
                       std::string& error) {
    std::ofstream out(path);
    if (!out) {
        error = "cannot write " + path;
        return false;
    }
    out << "# imustation parameters\n# sysid\tcompid\tname\tvalue\ttype\n";
    out << std::setprecision(9);
    for (const auto& e : entries)
        out << 1 << '\t' << 1 << '\t' << e.name << '\t' << e.value << '\t' << int(e.type) << '\n';
    if (!out) {
        error = "write failed: " + path;
        return false;
    }
    return true;
}

ParameterFileResult parseParameterText(const std::string& text, const std::string& sourceName) {
    ParameterFileResult result;
    result.opened = true;
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        std::istringstream fields(line);
        std::vector<std::string> tok;
        for (std::string t; fields >> t;) tok.push_back(t);
        if (tok.empty()) continue;
        ParameterFileEntry e;
        std::string valueText;
        if (tok.size() == 5) {
            e.name = tok[2];
            valueText = tok[3];
            try {
                const int type = std::stoi(tok[4]);
                if (type < 1 || type > 10) throw std::out_of_range("type");
                e.type = static_cast<uint8_t>(type);
            } catch (...) {
                result.errors.push_back(sourceName + ":" + std::to_string(lineNo) +
                                        ": bad parameter type '" + tok[4] + "'");
                continue;
            }
        } else if (tok.size() == 2) {
            e.name = tok[0];
            valueText = tok[1];
        } else {
            result.errors.push_back(sourceName + ":" + std::to_string(lineNo) +
                                    ": expected 'sysid compid NAME value type' or 'NAME value'");
            continue;
        }
        if (e.name.size() > 16) {
            result.errors.push_back(sourceName + ":" + std::to_string(lineNo) + ": name '" +
                                    e.name + "' longer than 16 characters");
            continue;
        }
        char* end = nullptr;
        const float v = std::strtof(valueText.c_str(), &end);
        if (end == valueText.c_str() || *end != '\0' || !std::isfinite(v)) {
            result.errors.push_back(sourceName + ":" + std::to_string(lineNo) + ": bad value '" +
                                    valueText + "' for " + e.name);
            continue;
        }
        e.value = v;
        result.entries.push_back(e);
    }
    return result;
}

ParameterFileResult loadParameterFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        ParameterFileResult r;
        r.errors.push_back("cannot open " + path);
        return r;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parseParameterText(buffer.str(), path);
}

}  // namespace imu::vehicle
