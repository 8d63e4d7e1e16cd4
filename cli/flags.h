#pragma once
// Flags: the small command-line parser every subcommand uses. Each flag has a type, a
// default and a help line; an unknown flag or a bad value is an error naming it.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mapping/common/status.h"

namespace richmap::cli {

class Flags {
 public:
  Flags(std::string command, std::string summary) : command_(std::move(command)), summary_(std::move(summary)) {}

  void String(const std::string& name, std::string fallback, std::string help, bool required = false);
  void Double(const std::string& name, double fallback, std::string help);
  void Int(const std::string& name, long long fallback, std::string help);
  void Bool(const std::string& name, std::string help);  // present = true
  // May be given several times (`--positives A --positives B`); each adds a value.
  void StringList(const std::string& name, std::string help, bool required = false);

  // Parses argv after the subcommand. `--help` sets help_requested().
  Status Parse(const std::vector<std::string>& args);

  bool help_requested() const { return help_requested_; }

  // For a subcommand's start: parses, prints the error (stderr) or the usage (--help, stdout),
  // and returns the exit status to end with (2 or 0), or nullopt to go on.
  std::optional<int> ParseForCommand(const std::vector<std::string>& args);
  std::string Usage() const;

  std::string GetString(const std::string& name) const;
  double GetDouble(const std::string& name) const;
  long long GetInt(const std::string& name) const;
  bool GetBool(const std::string& name) const;
  std::vector<std::string> GetStrings(const std::string& name) const;
  bool WasGiven(const std::string& name) const;
  bool Has(const std::string& name) const { return flags_.count(name) > 0; }  // declared

 private:
  enum class Type { kString, kDouble, kInt, kBool, kStringList };
  struct Flag {
    Type type;
    std::string value;
    std::string help;
    bool required = false;
    bool given = false;
    std::vector<std::string> values;  // kStringList
  };
  const Flag& Find(const std::string& name) const;

  std::string command_, summary_;
  std::vector<std::string> order_;
  std::map<std::string, Flag> flags_;
  bool help_requested_ = false;
};

}  // namespace richmap::cli
