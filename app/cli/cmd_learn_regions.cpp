// `chromaplan learn-regions`: learns a color map from hand-marked regions of
// ordinary photos (core/color/labelled_learning: a model per color, priors).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/file_io.hpp"
#include "chromaplan/color/labelled_learning.hpp"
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
    "Learns a color map from marked regions of BGR photos (any format OpenCV\n"
    "reads), converted to YCbCr, and writes a .cpmap color map. The marked pixels\n"
    "are taken as the truth: every one is used, each color gets the model that best\n"
    "predicts its held-out pixels, and colors are weighted by their priors.\n"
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
    "  --classes 1=green,2=white,4=white   mask value -> color for the masks after it\n"
    "                           (the first --classes also serves masks given before it);\n"
    "                           several values may share a color; 0 means 'not labelled'\n"
    "                           and cannot be listed; a listed value no mask holds is an\n"
    "                           error. `chromaplan masks` lists a mask's values.\n"
    "  The color name `unknown` (or `background`) marks negative samples: pixels that\n"
    "  must stay unlabelled (audience, boards, walls), e.g. --classes 6=unknown.\n"
    "Models:\n"
    "  --model KIND | COLOR=KIND   independent | full | mixture | histogram (repeatable);\n"
    "                           default: per color, the kind with the highest held-out\n"
    "                           likelihood (docs/color-maps.md, \"Labelled pixels\")\n"
    "  --components K           mixture components, 2..4 (default 3; auto tries 2, 3, 4)\n"
    "  --priors counts|equal|NAME=P,...   class priors (default counts: from the\n"
    "                           labelled pixels; given ones are normalised)\n"
    "  --unknown-bound D        label 0 also where a color's model is further than D\n"
    "                           Gaussian sigma (or the same share of its pixels) away,\n"
    "                           widened by what held-out frames need (default 0: none;\n"
    "                           mark `unknown` pixels instead, see docs/color-maps.md)\n"
    "  --reject-distance T      the paper's rule for guessed regions: drop pixels within\n"
    "                           T sigma of an earlier color (default 0: off)\n"
    "Options:\n"
    "  --out MAP                output .cpmap (refuses to overwrite without --force)\n"
    "  --force                  overwrite --out\n"
    "  --colors a,b,...         label order (default: order of first mention)\n"
    "  --display NAME=R,G,B     display color (default: by name, e.g. white, green)\n"
    "  --ycbcr bt601-full|bt601-limited   conversion convention (default bt601-full)\n"
    "  --variance-floor V       smallest variance of any model direction (default 2.25)\n"
    "A color with fewer than 30 pixels stays out of the map (a warning); if no color\n"
    "can be learnt, nothing is written and the exit code is 2.\n";

const std::set<std::string> kValueOpts = {"region", "regions",       "mask",           "classes",        "out",
                                          "colors", "display",       "ycbcr",          "model",          "components",
                                          "priors", "unknown-bound", "variance-floor", "reject-distance"};

struct Attached {
  std::string value;
  int image;     // -1 = every image
  size_t order;  // position in argv (which --classes a --mask follows)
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
      if (opt == name) out.push_back({v, image, i});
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
  const auto classLists = attachedOptions(argv, "classes");
  // Each --mask uses the nearest --classes before it; masks before the first
  // --classes use the first one (the usual `--mask m.png --classes ...`).
  std::vector<std::map<int, std::string>> classes;
  for (const Attached& c : classLists) classes.push_back(parseClassList(c.value, "--classes " + c.value));
  if (!masks.empty() && classes.empty()) throw cp::cli::UsageError("--mask needs --classes VALUE=NAME,...");
  if (masks.empty() && !classes.empty()) throw cp::cli::UsageError("--classes given without any --mask");
  std::vector<size_t> classesUsed(classes.size(), 0);
  for (const Attached& m : masks) {
    size_t which = 0;
    for (size_t c = 0; c < classLists.size(); ++c)
      if (classLists[c].order < m.order) which = c;
    ++classesUsed[which];
    for (const auto& [value, name] : classes[which])
      jobs.push_back(
          {name, m.image, {}, m.value, value, "--mask " + m.value + " (--classes " + classLists[which].value + ")"});
  }
  for (size_t c = 0; c < classes.size(); ++c)
    if (!classesUsed[c])
      throw cp::cli::UsageError("--classes " + classLists[c].value +
                                " applies to no --mask (each --classes serves the masks after it)");
  if (jobs.empty()) throw cp::cli::UsageError("no regions given (use --region, --regions or --mask)");
  if (images.empty()) throw cp::cli::UsageError("no images given");

  LabelledLearnOptions learn;
  const YcbcrConvention convention = parseConvention(args.getOr("ycbcr", "bt601-full"));
  learn.fit.varianceFloor = args.getDouble("variance-floor", learn.fit.varianceFloor);
  if (!(learn.fit.varianceFloor > 0)) throw cp::cli::UsageError("--variance-floor must be > 0");
  learn.rejectDistance = args.getDouble("reject-distance", 0);
  if (learn.rejectDistance < 0) throw cp::cli::UsageError("--reject-distance must be >= 0");
  learn.fit.mixtureComponents = static_cast<int>(args.getInt("components", learn.fit.mixtureComponents));
  if (learn.fit.mixtureComponents < 2 || learn.fit.mixtureComponents > 4)
    throw cp::cli::UsageError("--components must be 2, 3 or 4");
  for (const std::string& m : args.getAll("model")) {
    const auto eq = m.find('=');
    if (eq == std::string::npos) {
      if (learn.forceAll) throw cp::cli::UsageError("--model " + m + ": only one --model KIND for every color");
      learn.forceAll = parseModelKind(m);
    } else if (!learn.forcedKind.emplace(m.substr(0, eq), parseModelKind(m.substr(eq + 1))).second) {
      throw cp::cli::UsageError("--model " + m + ": color '" + m.substr(0, eq) + "' given twice");
    }
  }
  if (const auto pr = args.get("priors")) {
    if (*pr == "counts") {
      learn.priors = LabelledLearnOptions::Priors::kCounts;
    } else if (*pr == "equal") {
      learn.priors = LabelledLearnOptions::Priors::kEqual;
    } else {
      learn.priors = LabelledLearnOptions::Priors::kGiven;
      size_t st = 0;
      while (st <= pr->size()) {
        size_t e = pr->find(',', st);
        if (e == std::string::npos) e = pr->size();
        const std::string item = pr->substr(st, e - st);
        const auto eq = item.find('=');
        const auto p = eq == std::string::npos ? std::nullopt : cp::cli::parseDouble(item.substr(eq + 1));
        if (!p || !(*p > 0))
          throw cp::cli::UsageError("--priors: entry '" + item + "' is not NAME=P with P > 0 (or use counts/equal)");
        const std::string name = isUnknownClassName(item.substr(0, eq)) ? kUnknownClass : item.substr(0, eq);
        if (!learn.givenPriors.emplace(name, *p).second)
          throw cp::cli::UsageError("--priors: '" + name + "' given twice");
        st = e + 1;
      }
    }
  }

  std::map<std::string, Rgb> display;
  for (const std::string& d : args.getAll("display")) {
    const auto eq = d.find('=');
    if (eq == std::string::npos) throw cp::InputError("--display " + d + ": expected NAME=R,G,B");
    display[d.substr(0, eq)] = parseRgb(d.substr(eq + 1), "--display " + d);
  }
  // Colors in label order; the negative class is not a color of the map.
  LabelledInput in;
  auto addColor = [&](const std::string& name) {
    if (isUnknownClassName(name) || std::count(in.colors.begin(), in.colors.end(), name)) return;
    checkColorName(name);
    in.colors.push_back(name);
    in.display.push_back(display.count(name) ? display[name] : defaultDisplayColor(name));
  };
  auto labelOf = [&](const std::string& name) -> int {
    if (isUnknownClassName(name)) return 0;
    const auto it = std::find(in.colors.begin(), in.colors.end(), name);
    return it == in.colors.end() ? -1 : static_cast<int>(it - in.colors.begin()) + 1;
  };
  if (auto list = args.get("colors")) {
    size_t st = 0;
    while (st <= list->size()) {
      size_t e = list->find(',', st);
      if (e == std::string::npos) e = list->size();
      const std::string name = list->substr(st, e - st);
      if (isUnknownClassName(name)) throw cp::InputError("--colors: '" + name + "' is label 0, not a color");
      addColor(name);
      st = e + 1;
    }
    for (const Job& j : jobs)
      if (labelOf(j.color) < 0) throw cp::InputError(j.where + ": color '" + j.color + "' is not in --colors");
  } else {
    for (const Job& j : jobs) addColor(j.color);
  }
  if (in.colors.empty()) throw cp::InputError("every region is `unknown`: no color to learn");
  for (const auto& [name, kind] : learn.forcedKind)
    if (labelOf(name) < 0) throw cp::cli::UsageError("--model " + name + "=...: no region names color '" + name + "'");
  if (learn.priors == LabelledLearnOptions::Priors::kGiven)
    for (const auto& [name, p] : learn.givenPriors)
      if (labelOf(name) < 0) throw cp::cli::UsageError("--priors: no region names color '" + name + "'");
  in.samples.resize(in.colors.size() + 1);

  // Load and validate every input before learning anything.
  std::vector<cv::Mat> ycbcr;
  for (const std::string& path : images) ycbcr.push_back(toYcbcr(readImageBgr(path), ChannelOrder::kBgr, convention));
  std::map<std::pair<std::string, int>, cv::Mat> maskCache;
  std::map<int, int64_t> maskHits;  // pixels per --classes value over every mask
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
      addMaskedFolds(ycbcr[k], mask, k, static_cast<int>(images.size()), in.samples[labelOf(j.color)]);
    }
  }
  // A class that no mask holds is a wrong --classes or a wrong mask, not a color to skip.
  for (const auto& list : classes)
    for (const auto& [value, name] : list)
      if (maskHits[value] == 0)
        throw cp::InputError("--classes " + std::to_string(value) + "=" + name + ": no pixel of any --mask has value " +
                             std::to_string(value));

  const bool negatives = in.samples[0].size() > 0;
  learn.unknownBound = args.getDouble("unknown-bound", 0);
  if (learn.unknownBound < 0) throw cp::cli::UsageError("--unknown-bound must be >= 0");

  LabelledLearnResult r = learnFromLabelledPixels(in, learn);
  r.set.convention = convention;
  int learnt = 0;
  for (size_t i = 0; i < r.colors.size(); ++i) {
    const LabelledColorReport& c = r.colors[i];
    const bool isColor = i < in.colors.size();
    std::cout << (isColor ? std::to_string(i + 1) : std::string("0")) << " " << c.name << ": " << c.pixels << " pixels";
    if (c.rejected) std::cout << " (" << c.rejected << " rejected)";
    if (c.pixels >= static_cast<uint64_t>(minSamples(ModelKind::kIndependent))) {
      std::cout << ", " << modelKindName(c.kind);
      if (c.kind == ModelKind::kMixture) std::cout << " of " << c.components;
      std::cout << " (" << c.choice << "), prior " << c.prior;
      if (isColor) {
        ++learnt;
        const auto& mu = r.models[i]->mean();
        std::cout << "; mean Y,Cb,Cr = " << mu[0] << "," << mu[1] << "," << mu[2];
      }
      std::cout << "\n";
    } else {
      std::cout << "\n";
      std::cerr << "warning: " << (isColor ? "color '" + c.name + "'" : std::string("the unknown class")) << " has "
                << c.pixels << " pixels (at least " << minSamples(ModelKind::kIndependent)
                << " are needed) and stays out of the map\n";
    }
  }
  std::cout << "unknown bound " << learn.unknownBound << (negatives ? " (unknown pixels given)" : "") << "; fit "
            << static_cast<int>(r.fitMs) << " ms, map " << static_cast<int>(r.mapMs) << " ms\n";
  if (learnt == 0)
    throw cp::InputError("no color could be learnt (each needs at least " +
                         std::to_string(minSamples(ModelKind::kIndependent)) + " pixels); " + *out + " not written");
  MapBundle b;
  b.set = r.set;
  b.map = r.map;
  saveCpmap(*out, b);
  std::cout << "wrote " << *out << "\n";
  return cp::cli::kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("learn-regions", "learn a color map from marked regions of photos", run);
