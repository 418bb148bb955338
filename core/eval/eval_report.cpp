// The Markdown report of `chromaplan eval` (evaluationReport).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <numeric>
#include <sstream>

#include "chromaplan/eval/evaluation.hpp"
#include "chromaplan/run/light_change.hpp"
#include "chromaplan/world/illumination_schedule.hpp"

namespace cp {

namespace {

struct MeanSd {
  double mean = 0, sd = 0;
  int n = 0;
};
MeanSd meanSd(const std::vector<double>& v) {
  MeanSd m;
  m.n = static_cast<int>(v.size());
  if (v.empty()) return m;
  m.mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  double s = 0;
  for (double x : v) s += (x - m.mean) * (x - m.mean);
  m.sd = v.size() > 1 ? std::sqrt(s / (v.size() - 1)) : 0;
  return m;
}

std::string fmt(double v, int prec) {
  std::ostringstream ss;
  ss << std::fixed << std::setprecision(prec) << v;
  return ss.str();
}
std::string pm(const MeanSd& m, double scale, int prec, const char* unit) {
  if (m.n == 0) return "n/a";
  return fmt(m.mean * scale, prec) + " ± " + fmt(m.sd * scale, prec) + unit;
}
std::string pct(double v) {
  return fmt(100 * v, 1) + "%";
}
std::string pctOf(int ok, int n) {
  return n ? fmt(100.0 * ok / n, 0) + "%" : "n/a";
}

void append(PoseErrorStats& a, const PoseErrorStats& b) {
  a.ex.insert(a.ex.end(), b.ex.begin(), b.ex.end());
  a.ey.insert(a.ey.end(), b.ey.begin(), b.ey.end());
  a.eth.insert(a.eth.end(), b.eth.begin(), b.eth.end());
}
// "1.0 / 2.1 cm / 0.9°": mean absolute X, Y and θ errors.
std::string locCell(const PoseErrorStats& s) {
  if (s.ex.empty()) return "n/a";
  return fmt(100 * meanSd(s.ex).mean, 1) + " / " + fmt(100 * meanSd(s.ey).mean, 1) + " cm / " +
         fmt(meanSd(s.eth).mean * 180 / M_PI, 1) + "°";
}
std::string segCell(const MapScore& m) {
  return m.scored() ? pct(m.accuracy()) : "n/a";
}
std::string recallCell(const MapScore& m) {
  return m.scored() ? pct(m.meanRecall()) : "n/a";
}
// "unknown 12.0%, yellow 0.4%": where a color's true pixels went, as shares of its true
// pixels, largest first (at most three; "none" if the map labelled them all).
std::string missedCell(const ColorScore& c) {
  std::vector<std::pair<int64_t, std::string>> v;
  for (const auto& [label, n] : c.missedAs) v.emplace_back(-n, label);
  std::sort(v.begin(), v.end());
  std::string out;
  for (size_t i = 0; i < v.size() && i < 3; ++i)
    out += (i ? ", " : "") + v[i].second + " " + pct(static_cast<double>(-v[i].first) / c.truth);
  return out.empty() ? "none" : out;
}

// Everything the report sums over a set of trials (one configuration, or all).
struct Tally {
  int trials = 0, ok = 0, self = 0, ranNo = 0, okNo = 0, selfNo = 0, scored = 0, unchecked = 0;
  PoseErrorStats locL, locH, locS;
  MapScore segL, segH, segS;
  std::vector<double> timeToLearn, wall;
  std::map<std::string, int> categories, categoriesNo;  // trials per failure category
  HonestyCount honesty;
  int offCarpetTrials = 0, overlapTrials = 0;
  // Changes of light: trials in which a change began, in which every such change was
  // detected, and in which each was relearnt with every color valid at the end; trials
  // with an episode that answers no change; delays pooled over changes.
  int changed = 0, detected = 0, relearnt = 0, falseAlarmTrials = 0, watched = 0;
  int quick = 0;  // every change detected within 5 s and relearnt, every color valid at the end
  std::vector<double> detectionDelay, relearnTime;

  void addLight(const TrialResult& t) {
    watched += t.watchTime > 0 || !t.illuminationSchedule.empty();
    falseAlarmTrials += falseAlarms(t.lightChanges, t.relearns) > 0;
    if (t.lightChanges.empty()) return;
    ++changed;
    bool all = true, allRelearnt = true, allQuick = true;
    for (const LightChangeOutcome& o : matchLightChanges(t.lightChanges, t.relearns)) {
      all = all && o.episode >= 0;
      allQuick = allQuick && o.episode >= 0 && o.detectionDelay <= 5;
      allRelearnt = allRelearnt && o.relearnt;
      if (o.episode >= 0) detectionDelay.push_back(o.detectionDelay);
      if (o.relearnTime >= 0) relearnTime.push_back(o.relearnTime);
    }
    detected += all;
    relearnt += allRelearnt && t.selfCertified;
    quick += allQuick && allRelearnt && t.selfCertified;
  }

  void add(const TrialResult& t) {
    addLight(t);
    ++trials;
    ok += t.success;
    self += t.selfCertified;
    ranNo += t.ranNoRecovery;
    okNo += t.successNoRecovery;
    selfNo += t.selfCertifiedNoRecovery;
    scored += t.check != CheckOutcome::NotScored;
    unchecked += t.selfCertified && t.check == CheckOutcome::Unchecked;
    append(locL, t.locLearnt), append(locH, t.locHLabel), append(locS, t.locSupervised);
    segL.add(t.segLearnt), segH.add(t.segHLabel), segS.add(t.segSupervised);
    if (t.selfCertified) timeToLearn.push_back(t.timeToLearn);
    wall.push_back(t.wallSeconds);
    count(t.failures, categories);
    count(t.failuresNoRecovery, categoriesNo);
    honesty.add(t.honesty);
    offCarpetTrials += t.honesty.offCarpet > 0;
    overlapTrials += t.honesty.bodyOverlaps > 0;
  }
  static void count(const std::vector<TrialFailure>& v, std::map<std::string, int>& into) {
    std::vector<std::string> seen;
    for (const auto& f : v)
      if (std::find(seen.begin(), seen.end(), f.category) == seen.end()) seen.push_back(f.category);
    for (const auto& c : seen) ++into[c];
  }
  std::string successCell() const { return scored ? pctOf(ok, trials) : "n/a (not scored)"; }
  std::string successNoCell() const { return !ranNo ? "n/a" : scored ? pctOf(okNo, ranNo) : "n/a (not scored)"; }
  std::string categoriesCell() const {
    std::string s;
    for (const auto& [c, n] : categories) s += (s.empty() ? "" : ", ") + c + " " + std::to_string(n);
    return s.empty() ? "none" : s;
  }
};

const char* met(bool ok) {
  return ok ? "met" : "**not met**";
}

std::string median(std::vector<double> v, const char* unit) {
  if (v.empty()) return "n/a";
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return fmt(n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]), 1) + unit;
}

// "world / lab", "world / lab, then 60:dim".
std::string configKey(const TrialResult& t) {
  std::string key = t.world + (t.illumination.empty() ? "" : " / " + t.illumination);
  if (!t.illuminationSchedule.empty()) key += ", then " + formatIlluminationSchedule(t.illuminationSchedule);
  return key;
}

// The section on unknown starts (issue 13): only when some trial had one.
void unknownStartSection(std::ostringstream& md, const std::vector<TrialResult>& trials) {
  int n = 0, ok = 0, fixed = 0, wrongFix = 0, wrongEnd = 0, ambiguous = 0, switches = 0, kept = 0;
  std::vector<double> fix, learn;
  for (const auto& t : trials) {
    if (!t.unknownStart) continue;
    ++n;
    ok += t.success;
    if (t.fixTime >= 0) {
      ++fixed;
      fix.push_back(t.fixTime);
      wrongFix += t.fixWrongMode;
    }
    wrongEnd += t.finalWrongMode;
    ambiguous += t.ambiguous;
    switches += t.modeSwitches;
    kept += t.wrongColorsKept;
    if (t.success) learn.push_back(t.timeToLearn);
  }
  if (n == 0) return;
  md << "\n## Unknown start\n\n";
  md << "The planner was not told the start; the robot was put at a legal pose drawn uniformly from each trial's "
        "seed. *Wrong mode at fix*: the first confident fix was more than 0.5 m or 45° off the truth; *at end*: the "
        "run ended so. *Wrong colors kept*: learnt colors whose labels are mostly another color's pixels "
        "(precision < 30% over >= 200 labelled pixels). *Switches*: wrong-mode episodes caught (colors relabelled "
        "or relearnt).\n\n";
  md << "| trials | success | confident fix | median time to first fix | wrong mode at fix | wrong mode at end | "
        "ambiguous at end | switches | wrong colors kept | median time to learn (successes) |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|\n";
  md << "| " << n << " | " << pctOf(ok, n) << " | " << pctOf(fixed, n) << " | " << median(fix, " s") << " | "
     << pctOf(wrongFix, fixed) << " | " << pctOf(wrongEnd, n) << " | " << ambiguous << " | " << switches << " | "
     << kept << " | " << median(learn, " s") << " |\n";
}

// The section on changes of light (issue 10, item 4): only when some trial had a
// schedule, watched after learning, or relearnt.
void lightChangeSection(std::ostringstream& md, const std::vector<std::string>& order,
                        const std::map<std::string, Tally>& byConfig, const Tally& all) {
  md << "\n## Changes of light\n\n";
  md << "Per configuration: trials in which a change began within the run; *detected*: every such change was "
        "answered by a relearn episode detected after it and before the next; *delay*: detection time − change "
        "time (median over changes); *relearning*: last color relearnt and valid − detection (median); "
        "*relearnt and valid*: every change relearnt with no color failing, and every color valid at the end. "
        "The maps are scored under the light the schedule ends in (drives, landmark views and the references' "
        "views alike), so *seg HLabel* is HLabel under the new light. *False alarms*: trials with a relearn "
        "episode that answers no change (before the first change, or a second one after it).\n\n";
  md << "| configuration | trials | change began | change detected | detection delay (median) | relearning time "
        "(median) | every color relearnt and valid | seg learnt | seg HLabel (final light) | gap (HLabel − learnt) | "
        "false alarms |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto row = [&](const std::string& name, const Tally& c) {
    const std::string gap =
        c.segL.scored() && c.segH.scored() ? fmt(100 * (c.segH.accuracy() - c.segL.accuracy()), 1) + " points" : "n/a";
    md << "| " << name << " | " << c.trials << " | " << c.changed << " | " << pctOf(c.detected, c.changed) << " | "
       << median(c.detectionDelay, " s") << " | " << median(c.relearnTime, " s") << " | "
       << pctOf(c.relearnt, c.changed) << " | " << segCell(c.segL) << " | " << segCell(c.segH) << " | " << gap << " | "
       << c.falseAlarmTrials << " of " << c.trials << " |\n";
  };
  for (const auto& key : order) row(key, byConfig.at(key));
  if (order.size() > 1) row("**all**", all);
}

}  // namespace

std::string evaluationReport(const std::vector<TrialResult>& trials, const EvalOptions& opt) {
  std::map<std::string, Tally> byConfig;
  std::vector<std::string> order;
  Tally all;
  for (const auto& t : trials) {
    const std::string key = configKey(t);
    if (!byConfig.count(key)) order.push_back(key);
    byConfig[key].add(t);
    all.add(t);
  }
  std::ostringstream md;
  md << "# chromaplan evaluation\n\n";
  md << "Base seed " << opt.seed << ", " << opt.trials << " trial(s) per world, " << trials.size()
     << " trials. **Success** is ground-truth checked: the run certified itself (every color learnt and Valid()) "
        "AND every learnt color reaches >= 80% recall and >= 80% precision over at least 500 scored pixels of "
        "that color; a color with fewer pixels cannot be checked and its trial counts as *unchecked*, not as a "
        "success. *Self-certified* is the run's own verdict. Localization error is the mean absolute error at 6 "
        "test poses reached using only the map (learnt, HLabel, Gaussian). Scored pixels: the drive's frames with "
        "the learnt map plus standing views of every landmark, on the field and/or below the horizon (the world "
        "model's projection grown by 2 px, or below the horizon), against ground truth; accuracy and recall are "
        "pooled over those pixels. **HLabel** is a 64³ lookup table of majority votes over ground-truth pixels of "
        "other views (nearest fill over 2 cells), standing in for the paper's hand-labelled map; *Gaussian* is the "
        "independent-channel Gaussian fit to the same pixels. Neither reference sees a scored frame.\n\n";
  md << "| configuration | trials | success | self-certified | success w/o recovery | self-certified w/o recovery | "
        "loc learnt (X / Y / θ) | loc HLabel | loc Gaussian | seg learnt | seg HLabel | seg Gaussian | mean color "
        "recall learnt | mean color recall HLabel | failures | time to learn | wall per trial |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<double> rates, ratesSelf, ratesNo, ratesSelfNo;
  double worstGap = -1;
  std::string worstGapConfig = "n/a";
  for (const auto& key : order) {
    const Tally& c = byConfig[key];
    rates.push_back(static_cast<double>(c.ok) / c.trials);
    ratesSelf.push_back(static_cast<double>(c.self) / c.trials);
    if (c.ranNo) {
      ratesNo.push_back(static_cast<double>(c.okNo) / c.ranNo);
      ratesSelfNo.push_back(static_cast<double>(c.selfNo) / c.ranNo);
    }
    if (c.segL.scored() && c.segH.scored() && c.segH.accuracy() - c.segL.accuracy() > worstGap) {
      worstGap = c.segH.accuracy() - c.segL.accuracy();
      worstGapConfig = key;
    }
    md << "| " << key << " | " << c.trials << " | " << c.successCell() << " | " << pctOf(c.self, c.trials) << " | "
       << c.successNoCell() << " | " << (c.ranNo ? pctOf(c.selfNo, c.ranNo) : "n/a") << " | " << locCell(c.locL)
       << " | " << locCell(c.locH) << " | " << locCell(c.locS) << " | " << segCell(c.segL) << " | " << segCell(c.segH)
       << " | " << segCell(c.segS) << " | " << recallCell(c.segL) << " | " << recallCell(c.segH) << " | "
       << c.categoriesCell() << " | " << pm(meanSd(c.timeToLearn), 1, 1, " s") << " | " << fmt(meanSd(c.wall).mean, 1)
       << " s wall |\n";
  }
  auto worstOf = [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); };
  auto bestOf = [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); };
  const bool scored = all.scored > 0, ranNo = !ratesNo.empty();
  auto avg = [&](const std::vector<double>& v, bool have) {
    return have ? fmt(100 * meanSd(v).mean, 1) + " ± " + fmt(100 * meanSd(v).sd, 1) + "%" : std::string("n/a");
  };
  auto pctIf = [](double v, bool have) { return have ? fmt(100 * v, 0) + "%" : std::string("n/a"); };

  md << "\n## Overall, beside the paper (Sridharan & Stone, Table 1)\n\n";
  md << "Success rates are averaged over configurations (worst and best: the configuration's rate).\n\n";
  md << "| measure | paper, greedy | paper, hand-labelled | ICINCO 2008 | chromaplan learnt (recovery) | chromaplan "
        "learnt (no recovery) | chromaplan HLabel | chromaplan Gaussian |\n";
  md << "|---|---|---|---|---|---|---|---|\n";
  md << "| planning success (checked), average | 90.0 ± 10.7% | | 100% | " << avg(rates, scored) << " | "
     << avg(ratesNo, scored && ranNo) << " | | |\n";
  md << "| planning success (checked), worst | 70% | | | " << pctIf(worstOf(rates), scored) << " | "
     << pctIf(worstOf(ratesNo), scored && ranNo) << " | | |\n";
  md << "| planning success (checked), best | 100% | | | " << pctIf(bestOf(rates), scored) << " | "
     << pctIf(bestOf(ratesNo), scored && ranNo) << " | | |\n";
  md << "| planning success (self-certified), average | | | | " << avg(ratesSelf, true) << " | "
     << avg(ratesSelfNo, ranNo) << " | | |\n";
  md << "| planning success (self-certified), worst | | | | " << pctIf(worstOf(ratesSelf), true) << " | "
     << pctIf(worstOf(ratesSelfNo), ranNo) << " | | |\n";
  md << "| localization error X | 8.6 ± 3.7 cm | ≈6 cm | 7.6 cm | " << pm(meanSd(all.locL.ex), 100, 1, " cm") << " | | "
     << pm(meanSd(all.locH.ex), 100, 1, " cm") << " | " << pm(meanSd(all.locS.ex), 100, 1, " cm") << " |\n";
  md << "| localization error Y | 13.1 ± 5.3 cm | ≈8 cm | 11.1 cm | " << pm(meanSd(all.locL.ey), 100, 1, " cm")
     << " | | " << pm(meanSd(all.locH.ey), 100, 1, " cm") << " | " << pm(meanSd(all.locS.ey), 100, 1, " cm") << " |\n";
  md << "| localization error θ | 9.0 ± 7.7° | ≈4° | 9° | " << pm(meanSd(all.locL.eth), 180 / M_PI, 1, "°") << " | | "
     << pm(meanSd(all.locH.eth), 180 / M_PI, 1, "°") << " | " << pm(meanSd(all.locS.eth), 180 / M_PI, 1, "°") << " |\n";
  MapScore segNo;
  for (const auto& t : trials) segNo.add(t.segNoRecovery);
  md << "| segmentation accuracy | 96.7% | 99% | | " << segCell(all.segL) << " | " << segCell(segNo) << " | "
     << segCell(all.segH) << " | " << segCell(all.segS) << " |\n";
  md << "| mean per-color recall | | | | " << recallCell(all.segL) << " | " << recallCell(segNo) << " | "
     << recallCell(all.segH) << " | " << recallCell(all.segS) << " |\n";
  md << "| time to learn (robot, self-certified runs) | < 5 min | > 1 h labelling | ≈6 min | "
     << pm(meanSd(all.timeToLearn), 1, 1, " s") << " | | | |\n";
  md << "| wall time per trial (this machine) | | | | " << pm(meanSd(all.wall), 1, 1, " s wall") << " | | | |\n";

  // Targets of issue 9, every one against HLabel.
  md << "\n## Targets, against HLabel\n\n";
  md << "| target | measured | |\n|---|---|---|\n";
  const double rate = trials.empty() ? 0 : static_cast<double>(all.ok) / all.trials;
  md << "| success (checked) >= 99% | " << (scored ? pct(rate) : "n/a (not scored)") << " of " << all.trials
     << " trials (self-certified " << pctOf(all.self, all.trials) << ") | " << met(scored && rate >= 0.99) << " |\n";
  if (all.segL.scored() && all.segH.scored()) {
    const double gap = all.segH.accuracy() - all.segL.accuracy();
    md << "| segmentation learnt >= HLabel − 2 points | " << fmt(100 * all.segL.accuracy(), 1) << "% vs "
       << fmt(100 * all.segH.accuracy(), 1) << "% (gap " << fmt(100 * gap, 1) << " points); worst configuration "
       << worstGapConfig << " (gap " << fmt(100 * worstGap, 1) << " points) | " << met(worstGap <= 0.02) << " |\n";
    const ColorScore* worstColor = nullptr;
    for (const auto& c : all.segL.colors)
      if (c.truth > 0 && (!worstColor || c.recall() < worstColor->recall())) worstColor = &c;
    // The worst (configuration, color) with enough pixels to tell.
    std::string worstWorld = "n/a";
    double worstWorldRecall = 2;
    for (const auto& key : order)
      for (const auto& c : byConfig[key].segL.colors)
        if (c.truth >= ColorCheck::kMinPixels && c.recall() < worstWorldRecall)
          worstWorldRecall = c.recall(), worstWorld = key + ", " + c.color;
    md << "| every color's recall >= 90% (learnt map) | worst color over the set: "
       << (worstColor ? worstColor->color + " " + pct(worstColor->recall()) : "n/a")
       << "; worst in one configuration: " << worstWorld << " " << (worstWorldRecall <= 1 ? pct(worstWorldRecall) : "")
       << " | " << met(worstColor && worstColor->recall() >= 0.9) << " |\n";
  } else {
    md << "| segmentation and per-color recall | n/a (not scored: --no-localization) | |\n";
  }
  if (!all.locL.ex.empty() && !all.locH.ex.empty()) {
    const double dx = meanSd(all.locL.ex).mean - meanSd(all.locH.ex).mean;
    const double dy = meanSd(all.locL.ey).mean - meanSd(all.locH.ey).mean;
    const double dt = (meanSd(all.locL.eth).mean - meanSd(all.locH.eth).mean) * 180 / M_PI;
    md << "| localization within 2 cm / 2° of HLabel | learnt − HLabel: X " << fmt(100 * dx, 1) << " cm, Y "
       << fmt(100 * dy, 1) << " cm, θ " << fmt(dt, 1) << "° | " << met(dx <= 0.02 && dy <= 0.02 && dt <= 2) << " |\n";
  }
  if (all.changed > 0)
    md << "| change of light detected in <= 5 s, every color relearnt and valid, in >= 95% of trials | "
       << pctOf(all.quick, all.changed) << " of " << all.changed
       << " trials with a change (detected at all: " << pctOf(all.detected, all.changed) << ", detection delay median "
       << median(all.detectionDelay, " s") << ") | " << met(all.quick >= 0.95 * all.changed) << " |\n";
  if (all.watched > 0)
    md << "| no false alarm (relearning without a change) | " << all.falseAlarmTrials << " of " << all.trials
       << " trials | " << met(all.falseAlarmTrials == 0) << " |\n";
  md << "| true pose never leaves the carpet | " << all.honesty.offCarpet << " of " << all.honesty.poses
     << " true poses off the carpet, in " << all.offCarpetTrials << " trial(s) | " << met(all.honesty.offCarpet == 0)
     << " |\n";
  md << "| body never overlaps anything solid | " << all.honesty.bodyOverlaps << " of " << all.honesty.poses
     << " true poses overlapping a landmark, goal or wall, in " << all.overlapTrials << " trial(s) | "
     << met(all.honesty.bodyOverlaps == 0) << " |\n";

  if (all.segL.scored()) {
    md << "\n## Per-color recall and precision (pooled over all scored pixels)\n\n";
    md << "The learnt map's misses are its true pixels labelled otherwise, by label (unknown: label 0), as shares "
          "of the color's true pixels.\n\n";
    md << "| color | scored pixels | learnt recall | learnt precision | learnt misses as | HLabel recall | HLabel "
          "precision | Gaussian recall | Gaussian precision |\n|---|---|---|---|---|---|---|---|---|\n";
    auto find = [](const MapScore& m, const std::string& name) -> const ColorScore* {
      for (const auto& c : m.colors)
        if (c.color == name) return &c;
      return nullptr;
    };
    for (const auto& c : all.segL.colors) {
      const ColorScore* h = find(all.segH, c.color);
      const ColorScore* g = find(all.segS, c.color);
      md << "| " << c.color << " | " << c.truth << " | " << pct(c.recall()) << " | " << pct(c.precision()) << " | "
         << missedCell(c) << " | " << (h ? pct(h->recall()) : "n/a") << " | " << (h ? pct(h->precision()) : "n/a")
         << " | " << (g ? pct(g->recall()) : "n/a") << " | " << (g ? pct(g->precision()) : "n/a") << " |\n";
    }
  }

  if (all.watched > 0 || all.changed > 0 || all.falseAlarmTrials > 0) lightChangeSection(md, order, byConfig, all);
  unknownStartSection(md, trials);

  md << "\n## Failure categories\n\n";
  md << "Trials per category (a trial with several causes counts under each). lost: true pose error above 30 cm "
        "when the search failed; blocked: contacts with the solid world during a failed color's turns; not "
        "verified: self-certified but a color failed the ground-truth check; unchecked: self-certified but a color "
        "had fewer than 500 scored pixels.\n\n";
  md << "| category | trials (recovery) | trials (no recovery) |\n|---|---|---|\n";
  std::vector<std::string> cats = {failure::kBlocked,   failure::kLost,         failure::kRegionNotFound,
                                   failure::kTimeLimit, failure::kInvalidModel, failure::kNotVerified,
                                   failure::kUnchecked, failure::kOther};
  for (const auto& c : cats) {
    auto get = [&](const std::map<std::string, int>& m) {
      auto it = m.find(c);
      return it == m.end() ? 0 : it->second;
    };
    md << "| " << c << " | " << get(all.categories) << " | " << (ranNo ? std::to_string(get(all.categoriesNo)) : "n/a")
       << " |\n";
  }
  bool any = false;
  for (const auto& t : trials) {
    if (t.failures.empty()) continue;
    if (!any) md << "\nFailed trials (with recovery):\n\n";
    any = true;
    md << "- " << t.world << " trial " << t.trial << " (seed " << t.seed << "):";
    for (size_t i = 0; i < t.failures.size(); ++i)
      md << (i ? ";" : "") << " " << t.failures[i].category << " (" << t.failures[i].color
         << "): " << t.failures[i].detail;
    md << "\n";
  }
  return md.str();
}

}  // namespace cp
