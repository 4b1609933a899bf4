#include "args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace imu::cli {

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", u);
            out += buf;
        } else {
            out += c;
        }
    }
    return out;
}

int fail(const char* command, int code, const std::string& message) {
    std::fprintf(stderr, "imustation-cli %s: %s\n", command, printable(message).c_str());
    return code;
}

bool parseNumberList(const std::string& text, double* out, int count) {
    int n = 0;
    size_t begin = 0;
    while (begin <= text.size()) {
        size_t end = text.find(',', begin);
        if (end == std::string::npos) end = text.size();
        const std::string item = text.substr(begin, end - begin);
        char* stop = nullptr;
        errno = 0;
        const double v = std::strtod(item.c_str(), &stop);
        if (n >= count || item.empty() || *stop != '\0' || errno == ERANGE || !std::isfinite(v))
            return false;
        out[n++] = v;
        begin = end + 1;
    }
    return n == count;
}

Args::Args(const std::vector<std::string>& argv, std::set<std::string> valueOptions,
           std::set<std::string> flags) {
    for (size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (a.rfind("--", 0) != 0 || a == "--") {
            positional_.push_back(a);
            continue;
        }
        std::string name = a.substr(2), inlineValue;
        const auto eq = name.find('=');
        const bool hasInline = eq != std::string::npos;
        if (hasInline) {
            inlineValue = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (flags.count(name)) {
            flagsSeen_.insert(name);
        } else if (valueOptions.count(name)) {
            if (hasInline) {
                values_[name] = inlineValue;
                all_[name].push_back(inlineValue);
            } else if (i + 1 < argv.size()) {
                values_[name] = argv[++i];
                all_[name].push_back(values_[name]);
            } else if (error_.empty()) {
                error_ = "option --" + name + " needs a value";
            }
        } else if (error_.empty()) {
            error_ = "unknown option --" + name;
        }
    }
}

bool Args::has(const std::string& name) const {
    return flagsSeen_.count(name) > 0 || values_.count(name) > 0;
}

std::optional<std::string> Args::value(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::vector<std::string> Args::values(const std::string& name) const {
    const auto it = all_.find(name);
    return it == all_.end() ? std::vector<std::string>() : it->second;
}

std::string Args::valueOr(const std::string& name, const std::string& fallback) const {
    return value(name).value_or(fallback);
}

double Args::number(const std::string& name, double fallback) {
    const auto v = value(name);
    if (!v) return fallback;
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(v->c_str(), &end);
    if (v->empty() || *end != '\0' || errno == ERANGE || !std::isfinite(d)) {
        if (error_.empty()) error_ = "option --" + name + ": '" + *v + "' is not a number";
        return fallback;
    }
    return d;
}

long Args::integer(const std::string& name, long fallback) {
    const auto v = value(name);
    if (!v) return fallback;
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(v->c_str(), &end, 10);
    if (v->empty() || *end != '\0' || errno == ERANGE) {
        if (error_.empty()) error_ = "option --" + name + ": '" + *v + "' is not a whole number";
        return fallback;
    }
    return n;
}

}  // namespace imu::cli
