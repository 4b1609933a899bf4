#pragma once
// A small "--name value" / "--flag" parser for the sub-commands. Unknown options are errors.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace imu::cli {

// Text from a file or the command line made safe for a terminal: control bytes (and DEL) as
// \xNN, so a binary file's bytes in a message cannot move the cursor or change colours.
std::string printable(std::string_view text);

// "imustation-cli COMMAND: message" on stderr (made printable); returns code.
int fail(const char* command, int code, const std::string& message);

// Parses exactly `count` comma-separated finite numbers ("38.8,-1.2,24.2") into out.
bool parseNumberList(const std::string& text, double* out, int count);

class Args {
  public:
    // valueOptions take one value ("--out FILE"); flags take none ("--json").
    Args(const std::vector<std::string>& argv, std::set<std::string> valueOptions,
         std::set<std::string> flags);

    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }

    bool has(const std::string& name) const;
    std::optional<std::string> value(const std::string& name) const;
    std::string valueOr(const std::string& name, const std::string& fallback) const;
    // Every value of a repeatable option ("--forward A --forward B"), in order; value() is the
    // last.
    std::vector<std::string> values(const std::string& name) const;
    // Numeric options: on a malformed number sets error() and returns the fallback.
    double number(const std::string& name, double fallback);
    long integer(const std::string& name, long fallback);
    const std::vector<std::string>& positional() const { return positional_; }

  private:
    std::map<std::string, std::string> values_;
    std::map<std::string, std::vector<std::string>> all_;
    std::set<std::string> flagsSeen_;
    std::vector<std::string> positional_;
    std::string error_;
};

}  // namespace imu::cli
