#include "io/imu_csv.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <ostream>

#include "io/text_format.hpp"
#include "math/euler.hpp"

namespace imu::io {
namespace {

const std::vector<std::vector<std::string>> kImuLayouts = {
    {"t", "gx", "gy", "gz", "ax", "ay", "az", "mx", "my", "mz"}, {"t", "mx", "my", "mz"}};
const std::vector<std::vector<std::string>> kAttitudeLayouts = {
    {"t", "qw", "qx", "qy", "qz", "roll", "pitch", "yaw"}, {"t", "qw", "qx", "qy", "qz"}};

}  // namespace

void CsvDiagnostics::add(std::string message) {
    ++errorCount;
    if (messages.size() < kMaxMessages) messages.push_back(std::move(message));
}

ImuCsvReader::ImuCsvReader(std::istream& in) : table_(in, kImuLayouts) {}

ImuCsvLayout ImuCsvReader::layout() const {
    switch (table_.layoutIndex()) {
        case 0:
            return ImuCsvLayout::Full;
        case 1:
            return ImuCsvLayout::MagOnly;
        default:
            return ImuCsvLayout::Unknown;
    }
}

bool ImuCsvReader::next(ImuSample<double>& s) {
    while (table_.next(diag_, values_, present_)) {
        const ImuCsvLayout lay = layout();
        // The time is required; a sensor group may be all empty (no reading) but not partly.
        if (!present_[0]) {
            diag_.add(table_.where() + "column 't' is empty");
            continue;
        }
        bool valid[3] = {false, false, false};
        bool good = true;
        for (int g = 0; g < 3 && good; ++g) {
            if (lay == ImuCsvLayout::MagOnly && g < 2) continue;
            const int base = 1 + 3 * g;
            const int n = present_[base] + present_[base + 1] + present_[base + 2];
            if (n == 3) valid[g] = true;
            if (n == 1 || n == 2) {
                for (int k = 0; k < 3; ++k)
                    if (!present_[base + k]) {
                        diag_.add(table_.where() + "column '" + table_.columnName(base + k) +
                                  "' is empty while the other axes are not");
                        break;
                    }
                good = false;
            }
        }
        if (!good) continue;
        s = ImuSample<double>{};
        s.t = values_[0];
        s.gyro = quat::Vec3<double>(values_[1], values_[2], values_[3]);
        s.accel = quat::Vec3<double>(values_[4], values_[5], values_[6]);
        s.mag = quat::Vec3<double>(values_[7], values_[8], values_[9]);
        s.gyroValid = valid[0];
        s.accelValid = valid[1];
        s.magValid = valid[2];
        ++diag_.rowsRead;
        return true;
    }
    return false;
}

ImuCsvData readImuCsv(std::istream& in) {
    ImuCsvData data;
    ImuCsvReader reader(in);
    ImuSample<double> s;
    while (reader.next(s)) data.samples.push_back(s);
    data.layout = reader.layout();
    data.diagnostics = reader.diagnostics();
    return data;
}

ImuCsvData readImuCsvFile(const std::string& path) {
    if (path == "-") return readImuCsv(std::cin);
    std::ifstream f(path, std::ios::binary);
    if (!f) {
        ImuCsvData data;
        data.openError = "cannot open '" + path + "'";
        return data;
    }
    return readImuCsv(f);
}

ImuCsvWriter::ImuCsvWriter(std::ostream& out, bool header) : out_(out) {
    if (header) out_ << "t,gx,gy,gz,ax,ay,az,mx,my,mz\n";
}

void ImuCsvWriter::write(const ImuSample<double>& s) {
    std::string line;
    appendFormatted(line, "%.6f", s.t);
    auto group = [&](bool valid, const quat::Vec3<double>& v) {
        if (valid)
            appendFormatted(line, ",%.9g,%.9g,%.9g", v[0], v[1], v[2]);
        else
            line += ",,,";
    };
    group(s.gyroValid, s.gyro);
    group(s.accelValid, s.accel);
    group(s.magValid, s.mag);
    line += '\n';
    out_ << line;
}

AttitudeCsvWriter::AttitudeCsvWriter(std::ostream& out, EarthFrame frame, bool header)
    : out_(out), frame_(frame) {
    if (header) out_ << "t,qw,qx,qy,qz,roll,pitch,yaw\n";
}

void AttitudeCsvWriter::write(double t, const quat::Quat<double>& qNed) {
    const quat::Quat<double> q = frames::toFrame(qNed, frame_);
    const Euler<double> e = quat::toEuler(q);
    std::string line;
    appendFormatted(line, "%.6f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f\n", t, q[0], q[1], q[2], q[3],
                    e.roll, e.pitch, e.yaw);
    out_ << line;
}

TruthCsvWriter::TruthCsvWriter(std::ostream& out, EarthFrame frame, bool header)
    : out_(out), frame_(frame) {
    if (header) out_ << "t,qw,qx,qy,qz\n";
}

void TruthCsvWriter::write(double t, const quat::Quat<double>& qNed) {
    const quat::Quat<double> q = frames::toFrame(qNed, frame_);
    std::string line;
    appendFormatted(line, "%.6f,%.10f,%.10f,%.10f,%.10f\n", t, q[0], q[1], q[2], q[3]);
    out_ << line;
}

AttitudeCsvData readAttitudeCsv(std::istream& in) {
    AttitudeCsvData data;
    detail::TableReader table(in, kAttitudeLayouts);
    std::vector<double> v;
    std::vector<bool> present;
    while (table.next(data.diagnostics, v, present)) {
        const std::size_t need = table.layoutIndex() == 0 ? 8 : 5;
        bool all = true;
        for (std::size_t i = 0; i < need; ++i) {
            if (!present[i]) {
                data.diagnostics.add(table.where() + "column '" +
                                     table.columnName(static_cast<int>(i)) + "' is empty");
                all = false;
                break;
            }
        }
        if (!all) continue;
        TimedAttitude a;
        a.t = v[0];
        a.q = quat::Quat<double>(v[1], v[2], v[3], v[4]);
        const double norm = a.q.norm();
        if (norm < 0.5 || norm > 1.5) {
            data.diagnostics.add(table.where() + "quaternion norm " + std::to_string(norm) +
                                 " is far from 1");
            continue;
        }
        a.q /= norm;
        if (need == 8) {
            a.roll = v[5];
            a.pitch = v[6];
            a.yaw = v[7];
        } else {
            const Euler<double> e = quat::toEuler(a.q);
            a.roll = e.roll;
            a.pitch = e.pitch;
            a.yaw = e.yaw;
        }
        data.rows.push_back(a);
        ++data.diagnostics.rowsRead;
    }
    return data;
}

AttitudeCsvData readAttitudeCsvFile(const std::string& path) {
    if (path == "-") return readAttitudeCsv(std::cin);
    std::ifstream f(path, std::ios::binary);
    if (!f) {
        AttitudeCsvData data;
        data.openError = "cannot open '" + path + "'";
        return data;
    }
    return readAttitudeCsv(f);
}

}  // namespace imu::io
