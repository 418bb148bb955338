#include "common/args.hpp"

#include <cmath>
#include <cstdio>

#include "common/exit_codes.hpp"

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
    // "-x" is a mistyped option, not a file; "-" (stdin) and negative numbers stay positional.
    if (a.size() > 1 && a[0] == '-' && !parseDouble(a)) throw UsageError("unknown option " + a);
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

namespace {
// `convert` is a std::sto* function: it skips leading blanks and reports the characters used.
template <class T, class F>
std::optional<T> parseWhole(const std::string& s, F convert) {
  size_t used = 0;
  T out{};
  try {
    out = convert(s, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != s.size()) return std::nullopt;
  return out;
}
}  // namespace

std::optional<long> parseLong(const std::string& s) {
  return parseWhole<long>(s, [](const std::string& t, size_t* used) { return std::stol(t, used); });
}

std::optional<uint64_t> parseU64(const std::string& s) {
  if (s.empty() || s.find('-') != std::string::npos) return std::nullopt;  // stoull wraps negatives
  return parseWhole<uint64_t>(s, [](const std::string& t, size_t* used) { return std::stoull(t, used); });
}

std::optional<double> parseDouble(const std::string& s) {
  const auto v = parseWhole<double>(s, [](const std::string& t, size_t* used) { return std::stod(t, used); });
  if (v && !std::isfinite(*v)) return std::nullopt;
  return v;
}

std::optional<int> handleArguments(const char* program, const char* usage, const std::function<bool()>& parse) {
  try {
    if (parse()) return std::nullopt;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s (see --help)\n", program, e.what());
    return kBadInput;
  }
  std::fputs(usage, stdout);
  return kOk;
}

long Args::getInt(const std::string& opt, long fallback) const {
  auto v = get(opt);
  if (!v) return fallback;
  if (auto n = parseLong(*v)) return *n;
  throw UsageError("option --" + opt + " expects an integer, got '" + *v + "'");
}

uint64_t Args::getU64(const std::string& opt, uint64_t fallback) const {
  auto v = get(opt);
  if (!v) return fallback;
  if (auto n = parseU64(*v)) return *n;
  throw UsageError("option --" + opt + " expects an unsigned integer, got '" + *v + "'");
}

double Args::getDouble(const std::string& opt, double fallback) const {
  auto v = get(opt);
  if (!v) return fallback;
  if (auto x = parseDouble(*v)) return *x;
  throw UsageError("option --" + opt + " expects a number, got '" + *v + "'");
}

Size2 Args::getSize(const std::string& opt, Size2 fallback, int lo, int hi) const {
  auto v = get(opt);
  if (!v) return fallback;
  const auto x = v->find('x');
  if (x != std::string::npos) {
    const auto w = parseLong(v->substr(0, x)), h = parseLong(v->substr(x + 1));
    if (w && h && *w >= lo && *w <= hi && *h >= lo && *h <= hi) return {static_cast<int>(*w), static_cast<int>(*h)};
  }
  throw UsageError("option --" + opt + " expects WxH with sides " + std::to_string(lo) + ".." + std::to_string(hi) +
                   ", got '" + *v + "'");
}

}  // namespace cp::cli
