#include "log/tlog_export.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>
#include <memory>
#include <unordered_map>

#include "protocol/inspect.hpp"
#include "protocol/msg_sensor.hpp"

namespace imu::log {

namespace {

// A CSV file with a large output buffer, written with fwrite.
class CsvSink {
  public:
    static constexpr std::size_t kFlushAt = 1 << 20;
    explicit CsvSink(std::FILE* f) : file_(f) { line_.reserve(kFlushAt + 4096); }
    ~CsvSink() {
        if (file_) std::fclose(file_);
    }
    std::string& text() { return line_; }
    bool flushIfFull() { return line_.size() < kFlushAt || flush(); }
    bool flush() {
        const bool ok = std::fwrite(line_.data(), 1, line_.size(), file_) == line_.size();
        line_.clear();
        return ok;
    }
    bool close() {
        const bool ok = flush() && std::fclose(file_) == 0;
        file_ = nullptr;
        return ok;
    }
    std::uint64_t rows = 0;
    std::string name;

  private:
    std::FILE* file_;
    std::string line_;
};

void appendFixed(std::string& out, double value, int decimals) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
    out.append(buf, r.ptr);
}

void appendNumber(std::string& out, const mavlink::FieldValue& v) {
    char buf[64];
    std::to_chars_result r{};
    if (v.typeName == "float") {
        r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(v.number));
    } else if (v.typeName == "double") {
        r = std::to_chars(buf, buf + sizeof buf, v.number);
    } else if (v.isInteger && v.isSigned) {
        r = std::to_chars(buf, buf + sizeof buf, v.integer);
    } else if (v.isInteger) {
        r = std::to_chars(buf, buf + sizeof buf, v.unsignedInteger);
    } else {
        r = std::to_chars(buf, buf + sizeof buf, v.number);
    }
    out.append(buf, r.ptr);
}

void appendQuoted(std::string& out, std::string_view text) {
    out += '"';
    for (char c : text) {
        if (c == '"') out += '"';
        out += c;
    }
    out += '"';
}

void appendHeader(std::string& out, const mavlink::Frame& frame) {
    out += "time [s],unix_time [s],sysid,compid";
    mavlink::visitFrameFields(frame, [&](const mavlink::FieldValue& v) {
        out += ',';
        out += v.name;
        if (v.index >= 0) {
            out += '[';
            out += std::to_string(v.index);
            out += ']';
        }
        if (!v.unit.empty()) {
            out += " [";
            out += v.unit;
            out += ']';
        }
    });
    out += '\n';
}

}  // namespace

std::pair<std::size_t, std::size_t> recordsInRange(const TlogFile& file, const ExportRange& range) {
    // Log time in microseconds, saturated: a range of 1e300 s (or NaN) is not a valid integer.
    constexpr std::uint64_t kLast = std::numeric_limits<std::uint64_t>::max();
    const auto at = [&](double s) -> std::uint64_t {
        const double us = std::max(0.0, s) * 1e6 + 0.5;
        const std::uint64_t room = kLast - file.startUs();
        if (!(us < 18446744073709551616.0) || static_cast<std::uint64_t>(us) >= room) return kLast;
        return file.startUs() + static_cast<std::uint64_t>(us);
    };
    const std::size_t first = range.fromS ? file.lowerBound(at(*range.fromS)) : 0;
    const auto afterTo = [&](std::uint64_t us) {
        return us == kLast ? file.size() : file.lowerBound(us + 1);
    };
    const std::size_t last = range.toS ? afterTo(at(*range.toS)) : file.size();
    return {first, std::max(first, last)};
}

std::string isoTimeUtc(std::uint64_t unixUs) {
    const std::time_t t = static_cast<std::time_t>(unixUs / 1000000);
    std::tm tm{};
    ::gmtime_r(&t, &tm);
    char buf[48];
    const std::size_t n = std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
    std::snprintf(buf + n, sizeof buf - n, ".%03uZ", unsigned((unixUs / 1000) % 1000));
    return buf;
}

CsvExportReport exportCsv(const TlogFile& file, const std::string& directory,
                          const ExportRange& range) {
    CsvExportReport report;
    std::error_code ec;
    std::filesystem::create_directories(directory, ec);
    if (ec) {
        report.error = "cannot create folder '" + directory + "': " + ec.message();
        return report;
    }
    std::unordered_map<std::uint32_t, std::unique_ptr<CsvSink>> sinks;
    const auto [first, last] = recordsInRange(file, range);
    mavlink::Frame frame;
    const std::uint64_t startUs = file.startUs();
    for (std::size_t i = first; i < last && report.ok(); ++i) {
        if (!file.frame(i, frame) || mavlink::messageName(frame.msgid).empty()) {
            ++report.unknownRecords;
            continue;
        }
        auto& sink = sinks[frame.msgid];
        if (!sink) {
            const std::string name(mavlink::messageName(frame.msgid));
            const std::string path = (std::filesystem::path(directory) / (name + ".csv")).string();
            std::FILE* f = std::fopen(path.c_str(), "wb");
            if (!f) {
                report.error = "cannot write '" + path + "': " + std::strerror(errno);
                sinks.erase(frame.msgid);
                break;
            }
            sink = std::make_unique<CsvSink>(f);
            sink->name = name;
            report.files.push_back(path);
            appendHeader(sink->text(), frame);
        }
        std::string& out = sink->text();
        const std::uint64_t t = file.timeUs(i);
        appendFixed(out, t >= startUs ? double(t - startUs) * 1e-6 : -double(startUs - t) * 1e-6,
                    6);
        out += ',';
        appendFixed(out, double(t / 1000000), 0);
        char frac[16];
        std::snprintf(frac, sizeof frac, ".%06u", unsigned(t % 1000000));
        out += frac;
        out += ',';
        out += std::to_string(frame.sysid);
        out += ',';
        out += std::to_string(frame.compid);
        mavlink::visitFrameFields(frame, [&](const mavlink::FieldValue& v) {
            out += ',';
            if (v.isText)
                appendQuoted(out, v.text);
            else
                appendNumber(out, v);
        });
        out += '\n';
        ++sink->rows;
        ++report.rows;
        if (!sink->flushIfFull())
            report.error = "writing " + sink->name + ".csv failed (disk full?)";
    }
    for (auto& [id, sink] : sinks) {
        report.rowsPerMessage[sink->name] = sink->rows;
        if (!sink->close() && report.ok())
            report.error = "writing " + sink->name + ".csv failed (disk full?)";
    }
    return report;
}

GpxExportReport exportGpx(const TlogFile& file, const std::string& path, const ExportRange& range) {
    GpxExportReport report;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) {
        report.error = "cannot write '" + path + "': " + std::strerror(errno);
        return report;
    }
    std::string name = std::filesystem::path(file.path()).filename().string();
    std::string escaped;
    for (char c : name) {
        if (c == '&')
            escaped += "&amp;";
        else if (c == '<')
            escaped += "&lt;";
        else if (c == '>')
            escaped += "&gt;";
        else
            escaped += c;
    }
    std::fprintf(f,
                 "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                 "<gpx version=\"1.1\" creator=\"imustation\" "
                 "xmlns=\"http://www.topografix.com/GPX/1/1\">\n"
                 "  <trk>\n    <name>%s</name>\n    <trkseg>\n",
                 escaped.c_str());
    const auto [first, last] = recordsInRange(file, range);
    mavlink::Frame frame;
    for (std::size_t i = first; i < last; ++i) {
        if (!file.frame(i, frame)) continue;
        const auto gps = frame.as<mavlink::msg::GpsRawInt>();
        if (!gps) continue;
        if (gps->fixType < 2) {
            ++report.withoutFix;
            continue;
        }
        std::fprintf(f, "      <trkpt lat=\"%.7f\" lon=\"%.7f\">", gps->lat * 1e-7,
                     gps->lon * 1e-7);
        if (gps->fixType >= 3) std::fprintf(f, "<ele>%.3f</ele>", gps->alt * 1e-3);
        std::fprintf(f, "<time>%s</time>", isoTimeUtc(file.timeUs(i)).c_str());
        std::fprintf(f, "<fix>%s</fix>", gps->fixType >= 3 ? "3d" : "2d");
        std::fprintf(f, "<sat>%u</sat>", unsigned(gps->satellitesVisible));
        if (gps->eph != 0xFFFF) std::fprintf(f, "<hdop>%.2f</hdop>", gps->eph * 0.01);
        if (gps->epv != 0xFFFF) std::fprintf(f, "<vdop>%.2f</vdop>", gps->epv * 0.01);
        std::fprintf(f, "</trkpt>\n");
        ++report.points;
    }
    std::fprintf(f, "    </trkseg>\n  </trk>\n</gpx>\n");
    if (std::ferror(f) != 0) report.error = "writing '" + path + "' failed (disk full?)";
    if (std::fclose(f) != 0 && report.ok()) report.error = "writing '" + path + "' failed";
    return report;
}

}  // namespace imu::log
