// Tiny argument parser shared by the CLI's subcommands and the two GUI executables:
// positional arguments plus `--flag value` / `--flag=value` options. Unknown options
// and malformed numbers are a UsageError naming the option (exit 2).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace cp::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Whole-string numbers (no trailing characters; doubles finite); nullopt otherwise.
std::optional<long> parseLong(const std::string& s);
std::optional<uint64_t> parseU64(const std::string& s);  // decimal, no sign
std::optional<double> parseDouble(const std::string& s);

// main()'s argument handling: runs parse(), which fills the options and returns false
// for --help. Returns the exit code main() must return: 0 after printing `usage` for
// --help, kBadInput after printing "<program>: <message> (see --help)" for a UsageError;
// nullopt to go on.
std::optional<int> handleArguments(const char* program, const char* usage, const std::function<bool()>& parse);

struct Size2 {
  int w = 0, h = 0;
};

class Args {
 public:
  // valueOptions take a value; flagOptions are booleans; repeatable value options
  // may appear many times (e.g. --region).
  Args(const std::vector<std::string>& argv, const std::set<std::string>& valueOptions,
       const std::set<std::string>& flagOptions = {});

  bool has(const std::string& opt) const;
  bool wantsHelp() const { return help_; }
  std::optional<std::string> get(const std::string& opt) const;
  std::string getOr(const std::string& opt, const std::string& fallback) const;
  std::vector<std::string> getAll(const std::string& opt) const;
  long getInt(const std::string& opt, long fallback) const;
  // Unsigned 64-bit (seeds): the whole range, decimal.
  uint64_t getU64(const std::string& opt, uint64_t fallback) const;
  double getDouble(const std::string& opt, double fallback) const;
  // `WxH` with both sides in [lo, hi].
  Size2 getSize(const std::string& opt, Size2 fallback, int lo, int hi) const;
  const std::vector<std::string>& positional() const { return positional_; }
  // The positional arguments, which must be exactly `names` (e.g. {"MAP", "IMAGE"});
  // otherwise a UsageError naming the missing ones or quoting the stray ones.
  const std::vector<std::string>& requirePositional(const std::vector<std::string>& names) const;

 private:
  std::multimap<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

}  // namespace cp::cli
