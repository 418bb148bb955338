#include "cli/args.hpp"

#include <cmath>

namespace cp::cli {

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& valueOptions,
           const std::set<std::string>& flagOptions) {
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--help" || a == "-h") {
      help_ = true;
      continue;
    }
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a.substr(2);
      std::optional<std::string> inlineValue;
      if (auto eq = name.find('='); eq != std::string::npos) {
        inlineValue = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (flagOptions.count(name)) {
        if (inlineValue) throw UsageError("option --" + name + " takes no value");
        flags_.insert(name);
      } else if (valueOptions.count(name)) {
        if (inlineValue) {
          values_.emplace(name, *inlineValue);
        } else {
          if (i + 1 >= argv.size()) throw UsageError("option --" + name + " needs a value");
          values_.emplace(name, argv[++i]);
        }
      } else {
        throw UsageError("unknown option --" + name);
      }
      continue;
    }
    positional_.push_back(a);
  }
}

bool Args::has(const std::string& opt) const {
  return flags_.count(opt) || values_.count(opt);
}

const std::vector<std::string>& Args::requirePositional(const std::vector<std::string>& names) const {
  if (positional_.size() == names.size()) return positional_;
  std::string expected, problem;
  for (const auto& n : names) expected += (expected.empty() ? "" : " ") + n;
  for (size_t i = positional_.size(); i < names.size(); ++i) problem += " " + names[i];
  if (!problem.empty()) throw UsageError("expected " + expected + "; missing" + problem);
  bool bracketed = false;
  for (size_t i = names.size(); i < positional_.size(); ++i) {
    problem += (problem.empty() ? "'" : ", '") + positional_[i] + "'";
    bracketed |= positional_[i].rfind('[', 0) == 0;
  }
  throw UsageError("expected " + expected + "; unexpected argument " + problem +
                   (bracketed ? " (square brackets in a usage line mark an optional part: leave them out)" : ""));
}

std::optional<std::string> Args::get(const std::string& opt) const {
  auto it = values_.find(opt);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::getOr(const std::string& opt, const std::string& fallback) const {
  auto v = get(opt);
  return v ? *v : fallback;
}

std::vector<std::string> Args::getAll(const std::string& opt) const {
  std::vector<std::string> out;
  auto range = values_.equal_range(opt);
  for (auto it = range.first; it != range.second; ++it) out.push_back(it->second);
  return out;
}

long Args::getInt(const std::string& opt, long fallback) const {
  auto v = get(opt);
  if (!v) return fallback;
  size_t used = 0;
  long out = 0;
  try {
    out = std::stol(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v->size()) throw UsageError("option --" + opt + " expects an integer, got '" + *v + "'");
  return out;
}

uint64_t Args::getU64(const std::string& opt, uint64_t fallback) const {
  auto v = get(opt);
  if (!v) return fallback;
  size_t used = 0;
  uint64_t out = 0;
  try {
    if (!v->empty() && (*v)[0] != '-') out = std::stoull(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v->size())
    throw UsageError("option --" + opt + " expects an unsigned integer, got '" + *v + "'");
  return out;
}

double Args::getDouble(const std::string& opt, double fallback) const {
  auto v = get(opt);
  if (!v) return fallback;
  size_t used = 0;
  double out = 0;
  try {
    out = std::stod(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v->size() || !std::isfinite(out))
    throw UsageError("option --" + opt + " expects a number, got '" + *v + "'");
  return out;
}

}  // namespace cp::cli
