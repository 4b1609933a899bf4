#pragma once
// CSV files of the command-line tools.
//   input : t,gx,gy,gz,ax,ay,az,mx,my,mz   (s, rad/s, m/s^2, uT)  or  t,mx,my,mz (magnetometer)
//   output: t,qw,qx,qy,qz,roll,pitch,yaw    (attitude, rad, quaternion body-to-earth)
//   truth : t,qw,qx,qy,qz
// Header line optional (when present, columns are matched by name). CRLF, blank lines and a
// trailing comma are accepted. A bad row is skipped and reported: "line 17: column 'ay': 'abc' is
// not a number"; NaN/inf are rejected; a last line without newline that is short is reported as
// truncated. Readers never throw.
#include <cstddef>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "estimation/imu_sample.hpp"
#include "io/csv_lines.hpp"
#include "math/frames.hpp"
#include "math/quaternion.hpp"

namespace imu::io {

enum class ImuCsvLayout { Unknown, Full, MagOnly };

struct CsvDiagnostics {
    std::size_t rowsRead = 0;           // good data rows
    std::size_t errorCount = 0;         // bad rows (all counted)
    std::vector<std::string> messages;  // the first kMaxMessages, "line N: ..."
    static constexpr std::size_t kMaxMessages = 20;
    bool ok() const { return errorCount == 0; }
    // The first message, or "" when ok.
    std::string firstError() const { return messages.empty() ? std::string() : messages.front(); }
    void add(std::string message);
};

// Streaming reader (works on pipes). Bad rows are skipped, counted and described.
class ImuCsvReader {
  public:
    explicit ImuCsvReader(std::istream& in);
    // Next good row; false at end of input. For MagOnly rows gyro/accel are zero and invalid.
    bool next(ImuSample<double>& sample);
    ImuCsvLayout layout() const;
    const CsvDiagnostics& diagnostics() const { return diag_; }

  private:
    detail::TableReader table_;
    CsvDiagnostics diag_;
    std::vector<double> values_;
    std::vector<bool> present_;
};

struct ImuCsvData {
    ImuCsvLayout layout = ImuCsvLayout::Unknown;
    std::vector<ImuSample<double>> samples;
    CsvDiagnostics diagnostics;
    std::string openError;  // set when the file could not be opened
    bool ok() const { return openError.empty() && diagnostics.ok(); }
    std::string error() const { return openError.empty() ? diagnostics.firstError() : openError; }
};

ImuCsvData readImuCsv(std::istream& in);
// path "-" reads stdin.
ImuCsvData readImuCsvFile(const std::string& path);

// Writes the full input layout (header then rows), 9 significant digits.
class ImuCsvWriter {
  public:
    explicit ImuCsvWriter(std::ostream& out, bool header = true);
    void write(const ImuSample<double>& s);

  private:
    std::ostream& out_;
};

// Writes t,qw,qx,qy,qz,roll,pitch,yaw; q given in NED/FRD, converted to `frame`.
class AttitudeCsvWriter {
  public:
    AttitudeCsvWriter(std::ostream& out, EarthFrame frame, bool header = true);
    void write(double t, const quat::Quat<double>& qNed);

  private:
    std::ostream& out_;
    EarthFrame frame_;
};

// Writes t,qw,qx,qy,qz; q given in NED/FRD, converted to `frame`.
class TruthCsvWriter {
  public:
    TruthCsvWriter(std::ostream& out, EarthFrame frame, bool header = true);
    void write(double t, const quat::Quat<double>& qNed);

  private:
    std::ostream& out_;
    EarthFrame frame_;
};

struct TimedAttitude {
    double t = 0;
    quat::Quat<double> q = quat::identity<double>();  // as stored in the file (its frame)
    double roll = 0, pitch = 0, yaw = 0;              // rad; attitude files only (truth: from q)
};

struct AttitudeCsvData {
    std::vector<TimedAttitude> rows;
    CsvDiagnostics diagnostics;
    std::string openError;
    bool ok() const { return openError.empty() && diagnostics.ok(); }
    std::string error() const { return openError.empty() ? diagnostics.firstError() : openError; }
};

// Reads either t,qw,qx,qy,qz,roll,pitch,yaw or t,qw,qx,qy,qz (header optional).
AttitudeCsvData readAttitudeCsv(std::istream& in);
AttitudeCsvData readAttitudeCsvFile(const std::string& path);

}  // namespace imu::io
