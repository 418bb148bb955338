// Tiny argument parser shared by subcommands: positional arguments plus
// `--flag value` / `--flag=value` options. Unknown options are a usage error.
#pragma once

#include <cstdint>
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
