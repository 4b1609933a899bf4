#pragma once
// Line and field splitting shared by the CSV readers (internal to core/io).
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace imu::io::detail {

struct CsvLine {
    std::size_t number = 0;  // 1-based line number in the input
    std::vector<std::string>
        fields;  // trimmed; a single trailing empty field (trailing comma) kept
    bool endsWithoutNewline = false;  // the input ended inside this line
};

// Next non-blank, non-comment ('#') line. Strips CR, trims fields.
bool nextCsvLine(std::istream& in, std::size_t& lineCounter, CsvLine& line);

// Parses a finite number; on failure fills `why` ("'abc' is not a number", "'nan' is not finite").
bool parseFiniteNumber(const std::string& text, double& value, std::string& why);

// True when the text is a number (used to tell a header from data).
bool looksNumeric(const std::string& text);

std::string lowercase(std::string s);

}  // namespace imu::io::detail

namespace imu::io {
struct CsvDiagnostics;
}

namespace imu::io::detail {

// Reads rows of one of several column layouts. Column names are those of the widest layout
// (`layouts[0]`); every other layout is a subset. With a header, columns are matched by name
// (any order); without, the first row's field count picks the layout.
class TableReader {
  public:
    TableReader(std::istream& in, std::vector<std::vector<std::string>> layouts);

    // Next row: values indexed like layouts[0]; present[i] false for an empty field or a column the
    // layout lacks. Rows with errors are reported to diag and skipped. False at end of input or
    // after a fatal header error.
    bool next(CsvDiagnostics& diag, std::vector<double>& values, std::vector<bool>& present);
    // Index into layouts of the chosen layout, -1 while unknown.
    int layoutIndex() const { return layout_; }
    // Line number of the row last returned by next(), as "line N: ".
    std::string where() const { return "line " + std::to_string(rowLine_) + ": "; }
    const std::string& columnName(int canonicalIndex) const { return layouts_[0][canonicalIndex]; }

  private:
    bool readHeader(const CsvLine& line, CsvDiagnostics& diag);
    std::string layoutList() const;

    std::istream& in_;
    std::vector<std::vector<std::string>> layouts_;
    std::vector<int> target_;  // CSV column -> canonical index
    int layout_ = -1;
    std::size_t lineCounter_ = 0;
    std::size_t rowLine_ = 0;
    bool started_ = false;
    bool fatal_ = false;
};

}  // namespace imu::io::detail
