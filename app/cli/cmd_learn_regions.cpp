// `chromaplan learn-regions`: learns a color map from hand-marked regions of
// ordinary photos (LearnGaussParams per color, in order, then UpdateColorMap).
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/file_io.hpp"
#include "chromaplan/color/learn.hpp"
#include "chromaplan/color/ycbcr.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "cli/command.hpp"
#include "common/args.hpp"

namespace {

using namespace cp::color;
namespace fs = std::filesystem;

const char* kHelp =
    "usage: chromaplan learn-regions IMAGE... --out MAP [options]\n"
    "\n"
    "Learns one Gaussian per color from marked regions of BGR photos (any format\n"
    "OpenCV reads), converted to YCbCr, and writes a .cpmap color map.\n"
    "\n"
    "Regions (at least one source):\n"
    "  --region COLOR:x,y,w,h   rectangle of COLOR; applies to the IMAGE named just\n"
    "                           before it, or to every image if given before the first\n"
    "  --regions FILE.json      {\"regions\":[{\"color\":\"white\",\"rect\":[x,y,w,h],\n"
    "                           \"image\":\"a.png\"}]}; \"image\" is optional (default: every\n"
    "                           IMAGE) and relative to the JSON file's directory\n"
    "  --mask MASK.png          label mask for the preceding image (or every image): 8-bit,\n"
    "                           single-channel, or grey stored as RGB/RGBA (all channels\n"
    "                           equal; any other colour mask is refused)\n"
    "  --classes 1=white,...    mask value -> color; value 0 and unlisted values are ignored;\n"
    "                           a listed value that no mask holds is an error\n"
    "Options:\n"
    "  --out MAP                output .cpmap (refuses to overwrite without --force)\n"
    "  --force                  overwrite --out\n"
    "  --colors a,b,...         label order (default: order of first mention)\n"
    "  --display NAME=R,G,B     display color (default: by name, e.g. white, green)\n"
    "  --ycbcr bt601-full|bt601-limited   conversion convention (default bt601-full)\n"
    "  --unknown-bound D        Mahalanobis bound for label 0 (default 3.5; 0 disables)\n"
    "  --variance-floor V       per-channel variance floor (default 2.25)\n"
    "  --reject-distance T      reject pixels within T sigma of an earlier color (default 3.5)\n"
    "Colors are learnt in label order; each one rejects pixels close to the colors\n"
    "learnt before it, as in the paper's LearnGaussParams. A color with no accepted\n"
    "pixel stays out of the map (a warning).\n";

const std::set<std::string> kValueOpts = {"region",        "regions",        "mask",           "classes",
                                          "out",           "colors",         "display",        "ycbcr",
                                          "unknown-bound", "variance-floor", "reject-distance"};

struct Attached {
  std::string value;
  int image;  // -1 = every image
};

// Args loses the interleaving of positionals and options; recover which image
// each --region/--mask follows.
std::vector<Attached> attachedOptions(const std::vector<std::string>& argv, const std::string& name) {
  std::vector<Attached> out;
  int image = -1;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) == 0 && a.size() > 2) {
      std::string opt = a.substr(2);
      std::optional<std::string> inlineValue;
      if (auto eq = opt.find('='); eq != std::string::npos) {
        inlineValue = opt.substr(eq + 1);
        opt = opt.substr(0, eq);
      }
      if (!kValueOpts.count(opt)) continue;
      const std::string v = inlineValue ? *inlineValue : (i + 1 < argv.size() ? argv[++i] : "");
      if (opt == name) out.push_back({v, image});
      continue;
    }
    if (a != "-h") ++image;
  }
  return out;
}

Rgb parseRgb(const std::string& s, const std::string& what) {
  int r, g, b;
  char tail;
  if (std::sscanf(s.c_str(), "%d,%d,%d%c", &r, &g, &b, &tail) != 3 || r < 0 || r > 255 || g < 0 || g > 255 || b < 0 ||
      b > 255)
    throw cp::InputError(what + ": expected R,G,B with components 0..255, got '" + s + "'");
  return {static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b)};
}

cv::Rect parseRect(const std::string& s, const std::string& what) {
  int x, y, w, h;
  char tail;
  if (std::sscanf(s.c_str(), "%d,%d,%d,%d%c", &x, &y, &w, &h, &tail) != 4 || w <= 0 || h <= 0)
    throw cp::InputError(what + ": expected x,y,w,h with w,h > 0, got '" + s + "'");
  return {x, y, w, h};
}

struct Job {
  std::string color;
  int image;  // -1 = every image
  cv::Rect rect;
  std::string maskPath;  // if non-empty: use mask == maskValue instead of rect
  int maskValue = 0;
  std::string where;  // for messages
};

int run(const std::vector<std::string>& argv) {
  cp::cli::Args args(argv, kValueOpts, {"force"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return cp::cli::kOk;
  }
  std::vector<std::string> images = args.positional();
  const auto out = args.get("out");
  if (!out) throw cp::cli::UsageError("--out MAP is required");
  if (images.empty() && !args.has("regions")) throw cp::cli::UsageError("at least one IMAGE is required");
  checkOutputPath(*out, args.has("force"));

  std::vector<Job> jobs;
  for (const Attached& a : attachedOptions(argv, "region")) {
    const auto colon = a.value.rfind(':');
    if (colon == std::string::npos || colon == 0)
      throw cp::InputError("--region " + a.value + ": expected COLOR:x,y,w,h");
    jobs.push_back({a.value.substr(0, colon), a.image, parseRect(a.value.substr(colon + 1), "--region " + a.value), "",
                    0, "--region " + a.value});
  }
  if (auto rf = args.get("regions")) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(cp::readFileText(*rf));
    } catch (const nlohmann::json::exception& e) {
      throw cp::InputError(*rf + ": invalid JSON: " + e.what());
    }
    if (!j.is_object() || !j.contains("regions") || !j["regions"].is_array())
      throw cp::InputError(*rf + ": $.regions: expected an array");
    for (size_t i = 0; i < j["regions"].size(); ++i) {
      const auto& r = j["regions"][i];
      const std::string p = *rf + ": $.regions[" + std::to_string(i) + "]";
      if (!r.is_object() || !r.contains("color") || !r["color"].is_string())
        throw cp::InputError(p + ".color: expected a string");
      if (!r.contains("rect") || !r["rect"].is_array() || r["rect"].size() != 4)
        throw cp::InputError(p + ".rect: expected [x,y,w,h]");
      int v[4];
      for (int k = 0; k < 4; ++k) {
        if (!r["rect"][k].is_number_integer()) throw cp::InputError(p + ".rect: expected integers");
        v[k] = r["rect"][k].get<int>();
      }
      if (v[2] <= 0 || v[3] <= 0) throw cp::InputError(p + ".rect: width and height must be > 0");
      int image = -1;
      if (r.contains("image")) {
        if (!r["image"].is_string()) throw cp::InputError(p + ".image: expected a string");
        fs::path ip = r["image"].get<std::string>();
        if (ip.is_relative()) ip = fs::path(*rf).parent_path() / ip;
        std::error_code ec;
        const fs::path want = fs::weakly_canonical(ip, ec);
        for (size_t k = 0; k < images.size() && image < 0; ++k)
          if (fs::weakly_canonical(images[k], ec) == want) image = static_cast<int>(k);
        if (image < 0) {
          images.push_back(ip.string());
          image = static_cast<int>(images.size()) - 1;
        }
      }
      jobs.push_back({r["color"].get<std::string>(), image, {v[0], v[1], v[2], v[3]}, "", 0, p});
    }
  }
  const auto masks = attachedOptions(argv, "mask");
  std::map<int, std::string> classes;
  if (!masks.empty()) {
    if (!args.has("classes")) throw cp::cli::UsageError("--mask needs --classes VALUE=NAME,...");
    classes = parseClassList(*args.get("classes"), "--classes");
    for (const Attached& m : masks)
      for (const auto& [value, name] : classes)
        jobs.push_back({name, m.image, {}, m.value, value, "--mask " + m.value});
  }
  if (jobs.empty()) throw cp::cli::UsageError("no regions given (use --region, --regions or --mask)");
  if (images.empty()) throw cp::cli::UsageError("no images given");

  ColorModelSet set;
  set.convention = parseConvention(args.getOr("ycbcr", "bt601-full"));
  set.params.unknownBound = args.getDouble("unknown-bound", set.params.unknownBound);
  set.params.varianceFloor = args.getDouble("variance-floor", set.params.varianceFloor);
  if (!(set.params.varianceFloor > 0)) throw cp::cli::UsageError("--variance-floor must be > 0");
  LearnOptions learn;
  learn.otherColorDistance = args.getDouble("reject-distance", learn.otherColorDistance);

  std::map<std::string, Rgb> display;
  for (const std::string& d : args.getAll("display")) {
    const auto eq = d.find('=');
    if (eq == std::string::npos) throw cp::InputError("--display " + d + ": expected NAME=R,G,B");
    display[d.substr(0, eq)] = parseRgb(d.substr(eq + 1), "--display " + d);
  }
  auto addColor = [&](const std::string& name) {
    if (set.find(name)) return;
    set.add(name, display.count(name) ? display[name] : defaultDisplayColor(name));
  };
  if (auto list = args.get("colors")) {
    size_t s = 0;
    while (s <= list->size()) {
      size_t e = list->find(',', s);
      if (e == std::string::npos) e = list->size();
      addColor(list->substr(s, e - s));
      s = e + 1;
    }
    for (const Job& j : jobs)
      if (!set.find(j.color)) throw cp::InputError(j.where + ": color '" + j.color + "' is not in --colors");
  } else {
    for (const Job& j : jobs) addColor(j.color);
  }

  // Load and validate every input before learning anything.
  std::vector<cv::Mat> ycbcr;
  for (const std::string& path : images)
    ycbcr.push_back(toYcbcr(readImageBgr(path), ChannelOrder::kBgr, set.convention));
  std::map<std::pair<std::string, int>, cv::Mat> maskCache;
  std::map<int, int64_t> maskHits;  // pixels per --classes value over every mask
  // Per color: (image index, candidate mask) in the order given.
  std::vector<std::vector<std::pair<int, cv::Mat>>> work(set.size() + 1);
  for (const Job& j : jobs) {
    std::vector<int> targets;
    if (j.image >= 0)
      targets.push_back(j.image);
    else
      for (int k = 0; k < static_cast<int>(images.size()); ++k) targets.push_back(k);
    for (int k : targets) {
      cv::Mat mask = cv::Mat::zeros(ycbcr[k].size(), CV_8UC1);
      if (j.maskPath.empty()) {
        const cv::Rect bounds(0, 0, ycbcr[k].cols, ycbcr[k].rows);
        if ((j.rect & bounds) != j.rect)
          throw cp::InputError(j.where + ": rectangle lies outside " + images[k] + " (" + std::to_string(bounds.width) +
                               "x" + std::to_string(bounds.height) + ")");
        mask(j.rect).setTo(255);
      } else {
        auto key = std::make_pair(j.maskPath, k);
        if (!maskCache.count(key)) maskCache[key] = readLabelMask(j.maskPath, ycbcr[k].size());
        mask = maskCache[key] == j.maskValue;
        maskHits[j.maskValue] += cv::countNonZero(mask);
      }
      work[set.find(j.color)].emplace_back(k, mask);
    }
  }

  // A class that no mask holds is a wrong --classes or a wrong mask, not a color to skip.
  for (const auto& [value, name] : classes)
    if (maskHits[value] == 0)
      throw cp::InputError("--classes " + std::to_string(value) + "=" + name + ": no pixel of any --mask has value " +
                           std::to_string(value));

  for (size_t l = 1; l <= set.size(); ++l) {
    LearnResult total;
    for (const auto& [k, mask] : work[l]) {
      const LearnResult r = learnGaussParams(set, static_cast<Label>(l), ycbcr[k], mask, learn);
      total.candidate += r.candidate;
      total.accepted += r.accepted;
    }
    const ColorModel& c = set.at(static_cast<Label>(l));
    std::cout << l << " " << c.name << ": " << total.candidate << " candidate, " << total.accepted << " accepted";
    if (c.stats.count())
      std::cout << "; mean Y,Cb,Cr = " << c.stats.mean(0) << "," << c.stats.mean(1) << "," << c.stats.mean(2);
    std::cout << "\n";
    if (total.accepted == 0)
      std::cerr << "warning: color '" << c.name << "' learnt no pixels and stays out of the map\n";
  }
  saveCpmap(*out, bundleFromSet(set));
  std::cout << "wrote " << *out << "\n";
  return cp::cli::kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("learn-regions", "learn a color map from marked regions of photos", run);
