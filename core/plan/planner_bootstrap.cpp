// Beyond the paper (issue 13): learning colors from an unknown start pose.
//
//   floor color   look down at six headings; the color most of them agree on is the floor
//                 (a wall close by fills the view at a few headings only)
//   line color    turn in place; thin non-floor runs with floor above and below whose
//                 ground extent matches the lines' known width are line pixels
//   global fix    lines and walls weight particles spread over the whole carpet; the fix is
//                 taken once the cloud sits in a few tight modes on three images in a row
//   hypotheses    the heaviest mode is used; the other modes and the geometry's symmetries
//                 are kept as hypotheses. Each color learnt later tells what that surface
//                 would have been under each hypothesis: a hypothesis under which the region
//                 does not exist, or two learnt colors would be one, is dropped; one whose
//                 projections explain the segmentation clearly better takes over, and the
//                 colors learnt under the wrong mode are relabelled (or relearnt).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <set>

#include "chromaplan/color/segment.hpp"
#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/perception/recognition.hpp"
#include "chromaplan/plan/path_planner.hpp"
#include "chromaplan/plan/planner.hpp"
#include "chromaplan/util/math.hpp"

namespace cp {

namespace {

constexpr int kFloorViews = 6;
constexpr double kFloorTurnRate = 1.0, kLineTurnRate = 0.6, kLocalizeTurnRate = 0.5;
constexpr double kLocalizeTimeout = 30;  // robot seconds without a confident fix: go on with the best mode
constexpr double kChromaTolerance = 12;  // code values: one surface's chroma across views
constexpr int kMinLineColumns = 12;      // px: a line piece spans at least this many image columns
constexpr int kLineAttempts = 4;         // line scans (walking on between them) before giving up
// A hypothesis is settled once both it and the chosen mode were judged on this many pixels
// (where they predict differently) and one was contradicted more than kHypothesisRatio times as
// often as the other, plus half that many pixels.
constexpr int64_t kHypothesisPixels = 4000;
constexpr int64_t kHypothesisRatio = 2;
constexpr double kSettleTime =
    12;  // robot seconds at most turning in place to settle the modes (then settled while learning)

double lineWidth(const World& w) {
  double best = 1e9;
  for (const auto& o : w.objects)
    if (o.kind == ObjectKind::Line)
      for (const auto& r : o.regions) best = std::min(best, std::min(r.width, r.height));
  return best;
}

// `atFix` moved by the odometry since the fix (`odometry`: the robot in the frame of the fix).
Pose2 sinceFix(const Pose2& atFix, const Pose2& odometry) {
  return compose(atFix, OdometryDelta{odometry.x, odometry.y, odometry.theta});
}

// Whether the lines and walls look the same from `T(p)` as from p over the carpet.
bool geometrySymmetric(const ParticleFilter& pf, const World& w, const PlaneTransform& T) {
  double halfX = w.field.length / 2, halfY = w.field.width / 2;
  double sum = 0;
  int n = 0;
  for (double x = -halfX; x <= halfX; x += 0.1)
    for (double y = -halfY; y <= halfY; y += 0.1) {
      const Eigen::Vector2d q = T.apply(Eigen::Vector2d(x, y));
      sum += std::abs(pf.lineDistance(x, y) - pf.lineDistance(q.x(), q.y()));
      ++n;
    }
  return n > 0 && sum / n < 0.02;
}

}  // namespace

int firstColorOf(const World& w, ObjectKind kind) {
  for (const auto& o : w.objects)
    if (o.kind == kind && !o.regions.empty()) return o.regions.front().colorIndex;
  return -1;
}

std::string Planner::unknownStartProblem(const World& world) {
  const int floor = firstColorOf(world, ObjectKind::Carpet), line = firstColorOf(world, ObjectKind::Line);
  if (floor < 0)
    return "the world has no carpet region: an unknown start is bootstrapped from the floor's color, and there is "
           "none";
  if (line < 0)
    return "the world has no field lines: an unknown start learns the line color from thin structures of the "
           "lines' known width and localizes from them, and there are none (walls alone are not used to fix the pose)";
  // Line detection uses the world model's carpet and line colors, whatever their names
  // (field_colors.hpp): a carpet and lines of a known width are all the bootstrap needs.
  return "";
}

WalkCommand Planner::bootstrapStep(const Tick& t) {
  ++boot_.stageFrames;
  boot_.turned += std::abs(t.frame.odometry.dtheta);
  // The robot in the frame where the line scan began (odometry): the scan's points are kept there.
  if (boot_.stage >= 1) boot_.scanPose = compose(boot_.scanPose, t.frame.odometry);
  if (state_.phaseFrames == 1 && boot_.stage == 0 && boot_.views == 0) {
    boot_.stageStart = t.now;
    for (auto& p : progress_)
      if (p.colorIndex == firstColorOf(world_, ObjectKind::Carpet) ||
          p.colorIndex == firstColorOf(world_, ObjectKind::Line)) {
        p.startTime = t.now;
        p.attempts = 1;
      }
  }
  switch (boot_.stage) {
    case 0:
      return bootstrapFloor(t);
    case 1:
      return bootstrapLines(t);
    case 2:
      return bootstrapLocalize(t);
    default:
      return bootstrapSettle(t);
  }
}

bool Planner::learnPixels(int c, const std::vector<std::pair<cv::Mat, cv::Mat>>& views, double now, int64_t* pixels) {
  const color::Label label = labelOf(c);
  int64_t accepted = 0;
  for (const auto& [image, mask] : views)
    accepted += color::learnGaussParams(models_, label, image, mask, opt_.learn).accepted;
  *pixels = accepted;
  if (accepted == 0) return false;
  models_.at(label).enabled = true;
  rebuildMap(now);
  // Valid(): most views' candidate pixels come out in the new color.
  int pass = 0;
  for (const auto& [image, mask] : views) pass += color::isValid(map_, image, mask, label, opt_.validFraction);
  const bool ok = 2 * pass >= static_cast<int>(views.size());
  models_.at(label).valid = ok;
  if (!ok) {
    models_.at(label).enabled = false;
    models_.at(label).stats = color::GaussStats();
    rebuildMap(now);
    return false;
  }
  for (auto& p : progress_) {
    if (p.colorIndex != c) continue;
    p.learnt = p.valid = true;
    p.endTime = now;
    p.timeToLearn = now - p.startTime;
    p.framesUsed = static_cast<int>(views.size());
    p.pixelsAccepted = accepted;
  }
  const auto q = std::find(state_.queue.begin(), state_.queue.end(), c);
  if (q != state_.queue.end()) {
    state_.queue.erase(q);
    ++state_.orderIndex;
  }
  return true;
}

void Planner::bootstrapFailed(const std::string& why, double now) {
  // Nothing else can be learnt without a pose: every color fails with the reason.
  for (auto& p : progress_) {
    if (p.learnt) continue;
    p.gaveUp = true;
    p.failure = "unknown start: " + why;
    if (p.startTime < 0) p.startTime = now;
    p.endTime = now;
  }
  state_.queue.clear();
  boot_.note = why;
  boot_.stage = 4;
  enter(PlannerPhase::Done, "unknown start failed: " + why);
}

WalkCommand Planner::bootstrapFloor(const Tick& t) {
  const HeadAngles down{0, -0.75};
  WalkCommand cmd = t.look(down);
  if (boot_.turned < boot_.turnTarget) {
    cmd.turn = kFloorTurnRate;
    boot_.stageFrames = 0;
    return cmd;
  }
  if (boot_.stageFrames < opt_.settleFrames || !t.haveImage) return cmd;
  // The floor right in front of the camera: the lower middle of the image.
  const cv::Mat& img = t.frame.image;
  cv::Mat smooth;
  cv::GaussianBlur(img, smooth, cv::Size(3, 3), 0.8);
  const cv::Rect win(img.cols / 4, img.rows * 6 / 10, img.cols / 2, img.rows * 35 / 100);
  cv::Scalar mean, sd;
  cv::meanStdDev(smooth(win), mean, sd);
  floorStats_.push_back({mean[0], mean[1], mean[2], sd[0], sd[1], sd[2]});
  bootViews_.push_back({smooth, cv::Mat()});
  ++boot_.views;
  if (boot_.views < kFloorViews) {
    boot_.turnTarget = boot_.turned + 2 * kPi / kFloorViews;
    state_.lastEvent =
        "unknown start: floor view " + std::to_string(boot_.views) + " of " + std::to_string(kFloorViews);
    return cmd;
  }
  // The floor is the homogeneous color most headings agree on.
  const auto homogeneous = [&](const std::array<double, 6>& s) {
    return s[3] <= opt_.search.maxLumaSd && s[4] <= opt_.search.maxChromaSd && s[5] <= opt_.search.maxChromaSd;
  };
  const auto close = [&](const std::array<double, 6>& a, const std::array<double, 6>& b) {
    return std::hypot(a[1] - b[1], a[2] - b[2]) <= kChromaTolerance;
  };
  int best = -1, bestSupport = 0;
  for (size_t i = 0; i < floorStats_.size(); ++i) {
    if (!homogeneous(floorStats_[i])) continue;
    int support = 0;
    for (const auto& s : floorStats_) support += homogeneous(s) && close(floorStats_[i], s);
    if (support > bestSupport) best = static_cast<int>(i), bestSupport = support;
  }
  std::vector<std::pair<cv::Mat, cv::Mat>> views;
  if (best >= 0 && bestSupport >= 2) {
    double my = 0, mcb = 0, mcr = 0;
    std::vector<size_t> members;
    for (size_t i = 0; i < floorStats_.size(); ++i)
      if (homogeneous(floorStats_[i]) && close(floorStats_[best], floorStats_[i])) {
        members.push_back(i);
        my += floorStats_[i][0], mcb += floorStats_[i][1], mcr += floorStats_[i][2];
      }
    my /= members.size(), mcb /= members.size(), mcr /= members.size();
    for (size_t i : members) {
      const cv::Mat& s = bootViews_[i].first;
      cv::Mat mask;
      cv::inRange(s, cv::Scalar(my - 50, mcb - kChromaTolerance, mcr - kChromaTolerance),
                  cv::Scalar(my + 50, mcb + kChromaTolerance, mcr + kChromaTolerance), mask);
      mask.rowRange(0, s.rows * 4 / 10).setTo(0);  // the floor lies in the lower part
      views.push_back({s, mask});
    }
  }
  const int floor = firstColorOf(world_, ObjectKind::Carpet);
  int64_t pixels = 0;
  const bool ok = !views.empty() && learnPixels(floor, views, t.now, &pixels);
  bootViews_.clear();
  floorStats_.clear();
  boot_.views = 0;
  if (!ok) {
    if (++boot_.attempts >= 2) {
      bootstrapFailed("no floor color: the views down at " + std::to_string(kFloorViews) +
                          " headings agree on no homogeneous color, twice",
                      t.now);
      return t.hold();
    }
    boot_.turnTarget = boot_.turned + kPi / kFloorViews;  // look again between the first headings
    state_.lastEvent = "unknown start: the floor views agree on no color; looking again";
    return cmd;
  }
  boot_.learntFloorPixels = pixels;
  boot_.scanPose = Pose2{};
  boot_.stage = 1;
  boot_.attempts = 0;
  boot_.turnTarget = boot_.turned + 2 * kPi;
  boot_.stageFrames = 0;
  state_.lastEvent = "unknown start: learnt the floor color " + world_.colors[floor].name + " from " +
                     std::to_string(pixels) + " pixels";
  return cmd;
}

WalkCommand Planner::bootstrapLines(const Tick& t) {
  const HeadAngles head{0, -0.45};
  WalkCommand cmd = t.look(head);
  if (t.now < boot_.walkUntil) {
    cmd.forward = 0.6 * opt_.robot.maxForward;
    boot_.turnTarget += std::abs(t.frame.odometry.dtheta);  // turns while walking do not count
    boot_.stageFrames = 0;
    return cmd;
  }
  cmd.turn = kLineTurnRate;
  const int floor = firstColorOf(world_, ObjectKind::Carpet), line = firstColorOf(world_, ObjectKind::Line);
  const cv::Mat& labels = loc_.lastSegmentation();
  if (t.haveImage && !labels.empty() && boot_.stageFrames > opt_.settleFrames) {
    // Thin structures inside the floor: a run of non-floor pixels with floor just above
    // and below whose extent on the ground matches the lines' width.
    const auto& rc = opt_.robot;
    const Camera cam(rc.camera, CameraPose::fromRobot(Pose2{}, t.frame.head, rc.head));
    const Eigen::Vector3d eye = cam.pose().t;
    const auto ground = [&](double u, double v, Eigen::Vector2d* g) {
      const Eigen::Vector3d r = cam.ray(u, v);
      if (r.z() > -0.02) return false;
      const Eigen::Vector3d p = eye + r * (-eye.z() / r.z());
      *g = p.head<2>();
      return true;
    };
    const double w = lineWidth(world_);
    const uint8_t F = labelOf(floor);
    // Clearly not the floor: a hole in the floor's labels (vignetting, a darker patch) has the
    // floor's color and would otherwise pass for a thin structure.
    const color::GaussStats& fs = models_.at(F).stats;
    const double fy = fs.mean(0), fcb = fs.mean(1), fcr = fs.mean(2);
    const double yGap = 3 * std::max(8.0, std::sqrt(fs.variance(0)));
    const double cGap = 3 * std::max(4.0, std::sqrt(std::max(fs.variance(1), fs.variance(2))));
    const auto notFloor = [&](const cv::Vec3b& v) {
      return std::abs(v[0] - fy) > yGap || std::hypot(v[1] - fcb, v[2] - fcr) > cGap;
    };
    cv::Mat mask(labels.size(), CV_8UC1, cv::Scalar(0));
    for (int x = 0; x < labels.cols; ++x)
      for (int y = 2; y < labels.rows - 2; ++y) {
        if (labels.at<uint8_t>(y, x) == F || labels.at<uint8_t>(y - 1, x) != F || labels.at<uint8_t>(y - 2, x) != F)
          continue;
        int b = y;
        while (b + 1 < labels.rows && labels.at<uint8_t>(b + 1, x) != F) ++b;
        if (b + 2 >= labels.rows || labels.at<uint8_t>(b + 2, x) != F) {
          y = b;
          continue;
        }
        Eigen::Vector2d top, bottom;
        if (ground(x + 0.5, y, &top) && ground(x + 0.5, b + 1, &bottom) && bottom.norm() < 1.5) {
          // Seen obliquely a line is wider along the column: up to ~3.5 w at 75 degrees.
          const double extent = (top - bottom).norm();
          if (extent >= 0.5 * w && extent <= 3.5 * w)
            for (int v = y; v <= b; ++v)
              if (notFloor(t.frame.image.at<cv::Vec3b>(v, x))) mask.at<uint8_t>(v, x) = 255;
        }
        y = b;
      }
    // A line is long: keep only thin pieces that continue over many columns (speckle and
    // holes in the floor's labels do not).
    cv::Mat comp, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, comp, stats, centroids, 8);
    for (int i = 1; i < n; ++i)
      if (stats.at<int>(i, cv::CC_STAT_WIDTH) < kMinLineColumns) mask.setTo(0, comp == i);
    if (cv::countNonZero(mask) >= 4) {
      bootViews_.push_back({t.frame.image.clone(), mask});
      lineViewPoses_.push_back({boot_.scanPose, t.frame.head});
    }
  }
  if (boot_.turned < boot_.turnTarget) return cmd;
  // The line color is what most thin pixels share (a ball or a shadow is a minority).
  std::vector<double> cb, cr;
  for (const auto& [img, mask] : bootViews_)
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x)
        if (mask.at<uint8_t>(y, x)) {
          const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
          cb.push_back(v[1]);
          cr.push_back(v[2]);
        }
  int64_t pixels = 0;
  bool ok = false;
  if (cb.size() >= 60) {
    std::nth_element(cb.begin(), cb.begin() + cb.size() / 2, cb.end());
    std::nth_element(cr.begin(), cr.begin() + cr.size() / 2, cr.end());
    const double mcb = cb[cb.size() / 2], mcr = cr[cr.size() / 2];
    std::vector<std::pair<cv::Mat, cv::Mat>> views;
    for (auto& [img, mask] : bootViews_) {
      cv::Mat near;
      cv::inRange(img, cv::Scalar(0, mcb - 1.5 * kChromaTolerance, mcr - 1.5 * kChromaTolerance),
                  cv::Scalar(255, mcb + 1.5 * kChromaTolerance, mcr + 1.5 * kChromaTolerance), near);
      cv::Mat m = mask & near;
      if (cv::countNonZero(m) >= 4) views.push_back({img, m});
    }
    ok = !views.empty() && learnPixels(line, views, t.now, &pixels);
  }
  if (ok) {
    // The line scan's images hold line points too, now that the line color is known.
    const std::vector<bool> known = knownColors();
    for (size_t i = 0; i < bootViews_.size(); ++i) {
      cv::Mat labels;
      color::segment(map_, bootViews_[i].first, labels);
      const auto& [pose, head] = lineViewPoses_[i];
      const Camera rel(opt_.robot.camera, CameraPose::fromRobot(Pose2{}, head, opt_.robot.head));
      addScanPoints(recognizeObjects(world_, known, labels, rel).lines, pose);
    }
  }
  lineViewPoses_.clear();
  bootViews_.clear();
  boot_.views = 0;
  if (!ok) {
    if (++boot_.attempts >= kLineAttempts) {
      bootstrapFailed("no line color: " + std::to_string(kLineAttempts) +
                          " full turns found no thin structure of the lines' width inside the floor",
                      t.now);
      return t.hold();
    }
    // No line near: walk on (the body stops at anything solid) and scan again.
    boot_.walkUntil = t.now + 3.0;
    boot_.turnTarget = boot_.turned + 2 * kPi;
    state_.lastEvent = "unknown start: no line seen from here; walking on to look again";
    return cmd;
  }
  boot_.learntLinePixels = pixels;
  boot_.stage = 2;
  boot_.stageStart = t.now;
  boot_.stageFrames = 0;
  boot_.goodImages = 0;
  boot_.turnTarget = boot_.turned;  // search at once with the line scan's own images
  state_.lastEvent = "unknown start: learnt the line color " + world_.colors[line].name + " from " +
                     std::to_string(pixels) + " pixels; localizing globally";
  return cmd;
}

namespace {

struct ScanCandidate {
  Pose2 pose;  // of the scan's frame in the world
  double score = 0;
};

// Tempered log-likelihood of the scan's points from `pose`, as the filter scores line points.
double scanScore(const ParticleFilter& pf, const std::vector<Eigen::Vector2d>& pts, const std::vector<double>& sig,
                 const Pose2& pose) {
  const ParticleFilterOptions& o = pf.options();
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  double ll = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const double x = pose.x + c * pts[i].x() - s * pts[i].y(), y = pose.y + s * pts[i].x() + c * pts[i].y();
    const double d = pf.lineDistance(x, y) / sig[i];
    ll += std::log((1 - o.lineOutlier) * std::exp(-0.5 * d * d) + o.lineOutlier);
  }
  return o.lineTemper * ll;
}

// Correlative global search (exhaustive on a coarse grid, then refined): every legal pose
// of the scan's frame, best first, one per mode (no two within 0.4 m and 0.5 rad).
std::vector<ScanCandidate> globalScanSearch(const ParticleFilter& pf, const PathPlanner& paths, const World& w,
                                            const Pose2& robotInScan, const std::vector<Eigen::Vector2d>& pts,
                                            const std::vector<double>& sig) {
  // At most 120 points, evenly spread (the coarse grid visits ~10^5 poses).
  std::vector<Eigen::Vector2d> p;
  std::vector<double> q;
  const size_t stride = std::max<size_t>(1, pts.size() / 120);
  for (size_t i = 0; i < pts.size(); i += stride) p.push_back(pts[i]), q.push_back(std::max(0.05, sig[i]));
  const double halfX = w.field.length / 2 + w.field.border, halfY = w.field.width / 2 + w.field.border;
  constexpr double kStep = 0.15, kAngle = 4 * kPi / 180;
  std::vector<ScanCandidate> coarse;
  for (double x = -halfX; x <= halfX; x += kStep)
    for (double y = -halfY; y <= halfY; y += kStep)
      for (double a = -kPi; a < kPi; a += kAngle) {
        // The scan frame at (x, y, a) puts the robot at compose(frame, robotInScan): it must stand legally.
        const double c = std::cos(a), s = std::sin(a);
        const Eigen::Vector2d robot(x + c * robotInScan.x - s * robotInScan.y,
                                    y + s * robotInScan.x + c * robotInScan.y);
        if (!paths.free(robot, paths.robotRadius())) continue;
        coarse.push_back({Pose2{x, y, a}, scanScore(pf, p, q, Pose2{x, y, a})});
      }
  std::sort(coarse.begin(), coarse.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  if (coarse.size() > 150) coarse.resize(150);
  for (auto& cand : coarse) {
    // Hill-climb on a finer grid around each coarse winner.
    for (double step : {0.05, 0.02}) {
      const double astep = step * 0.6;
      bool improved = true;
      for (int it = 0; it < 6 && improved; ++it) {
        improved = false;
        const Pose2 c0 = cand.pose;
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int da = -1; da <= 1; ++da) {
              const Pose2 t{c0.x + dx * step, c0.y + dy * step, wrapAngle(c0.theta + da * astep)};
              const double sc = scanScore(pf, p, q, t);
              if (sc > cand.score + 1e-9) cand = {t, sc}, improved = true;
            }
      }
    }
  }
  std::sort(coarse.begin(), coarse.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  std::vector<ScanCandidate> modes;
  for (const auto& c : coarse) {
    bool dup = false;
    for (const auto& m : modes)
      dup |= std::hypot(m.pose.x - c.pose.x, m.pose.y - c.pose.y) < 0.4 &&
             std::abs(wrapAngle(m.pose.theta - c.pose.theta)) < 0.5;
    if (!dup) modes.push_back(c);
  }
  return modes;
}

// Share of the points within 2 sigma of a line or wall base from `pose`.
double scanFit(const ParticleFilter& pf, const std::vector<Eigen::Vector2d>& pts, const std::vector<double>& sig,
               const Pose2& pose) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  int in = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const double x = pose.x + c * pts[i].x() - s * pts[i].y(), y = pose.y + s * pts[i].x() + c * pts[i].y();
    in += pf.lineDistance(x, y) <= 2 * std::max(0.05, sig[i]);
  }
  return pts.empty() ? 0 : static_cast<double>(in) / pts.size();
}

}  // namespace

void Planner::addScanPoints(const LineObservation& lines, const Pose2& at) {
  const double c = std::cos(at.theta), s = std::sin(at.theta);
  for (const auto& p : lines.points) {
    boot_.scanPoints.emplace_back(at.x + c * p.x() - s * p.y(), at.y + s * p.x() + c * p.y());
    boot_.scanSigmas.push_back(lines.sigma(p));
  }
}

WalkCommand Planner::bootstrapLocalize(const Tick& t) {
  const double elapsed = t.now - boot_.stageStart;
  if (t.now < boot_.walkUntil) {
    // No lines near: walk straight on (the body stops at anything solid), head scanning.
    WalkCommand cmd = t.look(HeadAngles{0.8 * std::sin(1.6 * elapsed), -0.3});
    cmd.forward = 0.6 * opt_.robot.maxForward;
    return cmd;
  }
  WalkCommand cmd = t.look(HeadAngles{1.2 * std::sin(1.6 * elapsed), -0.3});
  cmd.turn = kLocalizeTurnRate;
  if (t.haveImage) addScanPoints(loc_.lastObservations().lines, boot_.scanPose);
  // One full turn of scanning, then a global search over every legal pose.
  if (boot_.turned < boot_.turnTarget) return cmd;
  ++boot_.scans;
  std::vector<ScanCandidate> modes;
  if (boot_.scanPoints.size() >= 40)
    modes = globalScanSearch(loc_.filter(), paths_, world_, boot_.scanPose, boot_.scanPoints, boot_.scanSigmas);
  const double fit = modes.empty() ? 0 : scanFit(loc_.filter(), boot_.scanPoints, boot_.scanSigmas, modes.front().pose);
  if (fit >= 0.6 || elapsed >= kLocalizeTimeout) {
    if (fit >= 0.6) boot_.fixAt = t.now;
    if (fit < 0.6)
      boot_.note = "no confident fix within " + std::to_string(static_cast<int>(kLocalizeTimeout)) +
                   " s (best pose explains " + std::to_string(static_cast<int>(100 * fit)) +
                   "% of the line points): went on with it";
    boot_.fixFit = fit;
    // Modes as the robot stands now: scan frame composed with the odometry since.
    std::vector<PoseMode> now;
    const double best = modes.empty() ? 0 : modes.front().score;
    for (const auto& m : modes) {
      // Within a factor e^2 of the best likelihood: a pose the lines cannot rule out.
      if (m.score < best - 2.0 || now.size() >= 6) break;
      const double cc = std::cos(m.pose.theta), ss = std::sin(m.pose.theta);
      PoseMode pm;
      pm.pose = Pose2{m.pose.x + cc * boot_.scanPose.x - ss * boot_.scanPose.y,
                      m.pose.y + ss * boot_.scanPose.x + cc * boot_.scanPose.y,
                      wrapAngle(m.pose.theta + boot_.scanPose.theta)};
      pm.weight = std::exp(m.score - best);
      pm.sdXY = 0.05, pm.sdTheta = 0.05;
      now.push_back(pm);
    }
    if (now.empty()) now.push_back(PoseMode{t.est, 1, 0.3, 0.3});
    takeFix(t, now);
    return t.hold();
  }
  // Too little seen from here: walk on and scan again (the points so far are kept).
  boot_.walkUntil = t.now + 2.5;
  boot_.turnTarget = boot_.turned + 2 * kPi;
  state_.lastEvent = "unknown start: " + std::to_string(boot_.scanPoints.size()) +
                     " line points do not fix the pose (best fit " + std::to_string(static_cast<int>(100 * fit)) +
                     "%); walking on to scan again";
  return cmd;
}

void Planner::takeFix(const Tick& t, const std::vector<PoseMode>& modes) {
  const PoseMode chosen = modes.empty() ? PoseMode{t.est, 1, 0.3, 0.3} : modes.front();
  boot_.fixPose = chosen.pose;
  boot_.chosenAtFix = chosen.pose;
  std::vector<Pose2> alternatives;
  std::vector<double> weights;
  std::vector<bool> fromSymmetry;
  for (size_t i = 1; i < modes.size(); ++i)
    if (modes[i].weight >= 0.05 * modes.front().weight) {
      alternatives.push_back(modes[i].pose);
      weights.push_back(modes[i].weight);
      fromSymmetry.push_back(false);
    }
  boot_.modesAtFix = 1 + static_cast<int>(alternatives.size());
  // The geometry's own symmetries (a half turn, quarter turns on a square field) are
  // hypotheses whether or not the cloud kept particles there.
  for (double a : {kPi, kPi / 2, -kPi / 2}) {
    PlaneTransform T;
    T.dtheta = a, T.c = std::cos(a), T.s = std::sin(a);
    if (!geometrySymmetric(loc_.filter(), world_, T)) continue;
    boot_.symmetric = true;
    const Pose2 q = T.apply(chosen.pose);
    bool dup = false;
    for (const auto& p : alternatives)
      dup |= std::hypot(p.x - q.x, p.y - q.y) < 0.3 && std::abs(wrapAngle(p.theta - q.theta)) < 0.5;
    if (dup) continue;
    alternatives.push_back(q);
    weights.push_back(0);
    fromSymmetry.push_back(true);
  }
  for (size_t i = 0; i < alternatives.size(); ++i) {
    ModeHypothesis h;
    h.toThis = transformBetween(chosen.pose, alternatives[i]);
    h.poseAtFix = alternatives[i];
    h.weightAtFix = weights[i];
    h.symmetry = fromSymmetry[i];
    h.relabel.assign(world_.colors.size(), -1);
    // The bootstrap's colors were learnt without a pose: the same under every hypothesis.
    for (const auto& p : progress_)
      if (p.learnt) h.relabel[p.colorIndex] = p.colorIndex;
    boot_.hypotheses.push_back(h);
  }
  loc_.filter().reset(chosen.pose, std::clamp(chosen.sdXY / std::sqrt(2.0), 0.03, 0.15),
                      std::clamp(chosen.sdTheta, 0.03, 0.2));
  boot_.stage = 3;
  boot_.stageStart = t.now;
  boot_.scanPose = Pose2{};  // odometry since the fix
  noteSettled(t.now);
  char buf[160];
  std::snprintf(buf, sizeof buf, "unknown start: %s fix at (%.2f, %.2f, %.0f deg), %d mode(s), %zu hypothesis(es)",
                boot_.fixAt >= 0 ? "first confident" : "unconfident", chosen.pose.x, chosen.pose.y,
                chosen.pose.theta * 180 / kPi, boot_.modesAtFix, boot_.hypotheses.size());
  if (boot_.hypotheses.empty()) {
    boot_.stage = 4;
    enter(PlannerPhase::SelectColor, buf);
  } else {
    state_.lastEvent = std::string(buf) + ": turning to settle them before learning";
  }
}

WalkCommand Planner::bootstrapSettle(const Tick& t) {
  // Before any landmark is learnt, settle the modes by what stands where (the floor color is
  // the same under every mode): turn in place, the head sweeping low over the field.
  const double elapsed = t.now - boot_.stageStart;
  if (t.haveImage) scoreHypotheses(t);
  bool open = false;
  for (const auto& h : boot_.hypotheses) open |= h.alive;
  if (!open || elapsed >= kSettleTime) {
    boot_.stage = 4;
    enter(PlannerPhase::SelectColor, open ? "unknown start: modes not settled by the floor alone; learning under "
                                            "the chosen one"
                                          : "unknown start: modes settled");
    return t.hold();
  }
  WalkCommand cmd = t.look(HeadAngles{1.0 * std::sin(1.3 * elapsed), -0.2});
  cmd.turn = kLocalizeTurnRate;
  return cmd;
}

namespace {
// The region under `T` of region `ri`: same kind and size, where T puts its centre.
int mapRegion(const World& w, const std::vector<PlacedRegion>& regions, int ri, const PlaneTransform& T) {
  const PlacedRegion& r = regions[ri];
  const Eigen::Vector2d c = T.apply(Eigen::Vector2d(r.center.head<2>()));
  int best = -1;
  double bestDist = 0.5;
  for (size_t j = 0; j < regions.size(); ++j) {
    const PlacedRegion& o = regions[j];
    if (w.objects[o.objectIndex].kind != w.objects[r.objectIndex].kind) continue;
    // Generated worlds do not mirror sizes and places exactly: a third of the size, 10 cm up or down.
    if (std::abs(o.width - r.width) > 0.35 * r.width || std::abs(o.height - r.height) > 0.35 * r.height) continue;
    if (std::abs(o.center.z() - r.center.z()) > 0.1) continue;
    const double d = (o.center.head<2>() - c).norm();
    if (d < bestDist) best = static_cast<int>(j), bestDist = d;
  }
  return best;
}
}  // namespace

bool Planner::modesUnsettled() const {
  return std::any_of(boot_.hypotheses.begin(), boot_.hypotheses.end(), [](const auto& h) { return h.alive; });
}

void Planner::noteSettled(double now) {
  if (boot_.settledAt < 0 && !modesUnsettled()) boot_.settledAt = now;
}

bool Planner::regionModeInvariant(int ri) const {
  for (const auto& h : boot_.hypotheses) {
    if (!h.alive) continue;
    const int m = mapRegion(world_, regions_, ri, h.toThis);
    if (m < 0 || regions_[m].colorIndex != regions_[ri].colorIndex) return false;
  }
  return true;
}

namespace {
// What the pixels of region `ri` seen by `at` show when the camera really is `other`: the
// standing region covering most of them (-1: mostly floor, lines, clutter or nothing modelled,
// -2: `ri` is not in view from `at`). Generated worlds do not mirror sizes and places exactly,
// so the region where a hypothesis' transform puts `ri` need not be of its size.
int regionUnder(const World& w, const Camera& at, const Camera& other, int ri) {
  const ModelProjection here = projectModel(w, at, /*includeClutter=*/true);
  const cv::Mat mask = here.maskOfRegion(ri);
  const int n = cv::countNonZero(mask);
  if (n < 50) return -2;
  const ModelProjection there = projectModel(w, other, /*includeClutter=*/true);
  std::vector<int> votes(there.regions.size() + 1, 0);
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (mask.at<uint8_t>(y, x)) ++votes[there.regionIds.at<uint16_t>(y, x)];
  int best = -1, bestVotes = 0;
  for (size_t id = 1; id < votes.size(); ++id) {
    const WorldObject& o = w.objects[there.regions[id - 1].objectIndex];
    if (o.kind == ObjectKind::Carpet || o.kind == ObjectKind::Line || !o.labelled()) continue;
    if (votes[id] > bestVotes) best = static_cast<int>(id) - 1, bestVotes = votes[id];
  }
  return 2 * bestVotes >= n ? best : -1;
}
}  // namespace

namespace {
// Whether colors a and b were learnt alike: one surface seen in two views under the same light
// (chroma within the bootstrap's tolerance).
bool sameLearntColor(const color::ColorModelSet& models, int a, int b) {
  const color::GaussStats& x = models.at(labelOf(a)).stats;
  const color::GaussStats& y = models.at(labelOf(b)).stats;
  return std::hypot(x.mean(1) - y.mean(1), x.mean(2) - y.mean(2)) <= kChromaTolerance &&
         std::abs(x.mean(0) - y.mean(0)) <= 40;
}

// A hypothesis under which two colors learnt since the fix came from one surface color while
// their models look alike: the chosen mode says they are two colors, so it is contradicted.
int hypothesisJoiningLearntColors(const World& w, const color::ColorModelSet& models,
                                  const std::vector<ModeHypothesis>& hyps, const std::vector<int>& learntRegion,
                                  std::string* why) {
  for (size_t i = 0; i < hyps.size(); ++i) {
    const ModeHypothesis& h = hyps[i];
    if (!h.alive) continue;
    for (size_t a = 0; a < learntRegion.size(); ++a)
      for (size_t b = a + 1; b < learntRegion.size(); ++b) {
        if (learntRegion[a] < 0 || learntRegion[b] < 0 || h.relabel[a] < 0 || h.relabel[a] != h.relabel[b]) continue;
        if (!sameLearntColor(models, static_cast<int>(a), static_cast<int>(b))) continue;
        *why = w.colors[a].name + " and " + w.colors[b].name +
               " were learnt as one color (their models agree), which the chosen mode cannot explain; under another "
               "mode both are " +
               w.colors[h.relabel[a]].name;
        return static_cast<int>(i);
      }
  }
  return -1;
}
}  // namespace

int Planner::learntAlike(const color::ColorModelSet& set, int c) const {
  for (const auto& p : progress_)
    if (p.colorIndex != c && p.learnt && set.at(labelOf(p.colorIndex)).stats.count() > 0 &&
        sameLearntColor(set, c, p.colorIndex))
      return p.colorIndex;
  return -1;
}

namespace {
constexpr int64_t kContradictionPixels = 2000;  // labelled pixels before a color's labels are judged
constexpr double kContradictionShare = 0.3;     // below this share on its own regions: contradicted

// Colors learnt after the fix (the floor and line colors are learnt without a pose).
bool learntUnderAMode(const World& w, int c) {
  return c != firstColorOf(w, ObjectKind::Carpet) && c != firstColorOf(w, ObjectKind::Line);
}
}  // namespace

void Planner::countLabelPrecision(const Tick& t) {
  if (boot_.stage < 4 || state_.phase == PlannerPhase::Learn || state_.phase == PlannerPhase::Validate ||
      state_.phase == PlannerPhase::Relocalize || !localizedWell(2.0))
    return;
  const cv::Mat& seg = loc_.lastSegmentation();
  if (seg.empty()) return;
  std::vector<int> colors;
  for (const auto& p : progress_)
    if (p.learnt && learntUnderAMode(world_, p.colorIndex)) colors.push_back(p.colorIndex);
  if (colors.empty()) return;
  const auto& rc = opt_.robot;
  const ModelProjection mp = projectModel(
      world_, Camera(rc.camera, CameraPose::fromRobot(t.est, t.frame.head, rc.head)), /*includeClutter=*/true);
  cv::Mat predicted(mp.regionIds.size(), CV_8UC1, cv::Scalar(0));  // labelled color + 1 the model shows
  for (int y = 0; y < predicted.rows; ++y)
    for (int x = 0; x < predicted.cols; ++x) {
      const int id = mp.regionIds.at<uint16_t>(y, x);
      if (id == 0) continue;
      const PlacedRegion& r = regions_[id - 1];
      if (world_.objects[r.objectIndex].labelled())
        predicted.at<uint8_t>(y, x) = static_cast<uint8_t>(r.colorIndex + 1);
    }
  // Next to a region of the color counts as on it: a small pose error moves the projection.
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7));
  for (int c : colors) {
    const cv::Mat labelled = seg == c + 1;
    const int n = cv::countNonZero(labelled);
    if (n == 0) continue;
    cv::Mat on;
    cv::dilate(predicted == c + 1, on, k);
    labelled_[c] += n;
    labelledOnRegion_[c] += cv::countNonZero(labelled & on);
  }
}

bool Planner::forgetContradictedColors(double now) {
  bool requeued = false, forgot = false;
  std::string event;
  for (auto& p : progress_) {
    const int c = p.colorIndex;
    if (!p.learnt || !learntUnderAMode(world_, c) || labelled_[c] < kContradictionPixels) continue;
    const double share = static_cast<double>(labelledOnRegion_[c]) / static_cast<double>(labelled_[c]);
    if (share >= kContradictionShare) continue;
    // Its labels are mostly where the pose in use puts no region of it: it was learnt from
    // another surface (a wrong mode's region, or a region that was not where it was modelled).
    ColorContradiction cc;
    cc.t = now;
    cc.color = p.name;
    cc.pixels = labelled_[c];
    cc.onRegion = share;
    cc.relearnt = !recheckRelearnt_[c];
    boot_.contradicted.push_back(cc);
    const color::Label label = labelOf(c);
    models_.at(label).stats = color::GaussStats();
    models_.at(label).enabled = false;
    models_.at(label).valid = false;
    p.learnt = p.valid = false;
    if (learntRegion_[c] >= 0) contradictedObject_[c] = regions_[learntRegion_[c]].objectIndex;
    learntRegion_[c] = -1;
    for (auto& h : boot_.hypotheses) h.relabel[c] = -1;
    labelled_[c] = labelledOnRegion_[c] = 0;
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s forgotten: %.0f%% of its %lld labelled pixels lie on a modelled %s region",
                  p.name.c_str(), 100 * share, static_cast<long long>(cc.pixels), p.name.c_str());
    event += (event.empty() ? "" : "; ") + std::string(buf);
    forgot = true;
    if (cc.relearnt) {
      recheckRelearnt_[c] = true;
      p.gaveUp = false;
      p.failure = "learnt from another surface: relearning";
      state_.queue.push_back(c);
      requeued = true;
    } else {
      p.gaveUp = true;
      p.failure = std::string(buf) + " (after relearning it once): not kept";
    }
  }
  if (!forgot) return false;
  rebuildMap(now);
  state_.lastEvent = "unknown start: " + event + (requeued ? "; relearning" : "");
  return requeued;
}

void Planner::hypothesesAfterLearning(int c, int region) {
  if (region < 0 || boot_.stage < 4) return;
  learntRegion_[c] = region;
  const auto& rc = opt_.robot;
  const Pose2 est = loc_.estimate();
  const Camera at(rc.camera, CameraPose::fromRobot(est, state_.targetHead, rc.head));
  for (auto& h : boot_.hypotheses) {
    if (!h.alive) continue;
    // Under this hypothesis the color came from the region of the same kind and size where its
    // transform puts the learnt one; where there is none (generated worlds do not mirror sizes
    // and places exactly), from what the hypothesis' projection of the planned view shows there
    // (the view the search ended at may differ a little). -1: nothing that stands there (the
    // image test then judges it).
    int mapped = mapRegion(world_, regions_, region, h.toThis);
    if (mapped < 0) {
      const Camera other(rc.camera, CameraPose::fromRobot(h.toThis.apply(est), state_.targetHead, rc.head));
      mapped = std::max(-1, regionUnder(world_, at, other, region));
    }
    h.relabel[c] = mapped < 0 ? -1 : regions_[mapped].colorIndex;
    if (mapped < 0) continue;
    for (size_t o = 0; o < h.relabel.size(); ++o)
      if (static_cast<int>(o) != c && h.relabel[o] >= 0 && h.relabel[o] == h.relabel[c] &&
          !sameLearntColor(models_, c, static_cast<int>(o))) {
        // Two different-looking colors cannot both be one surface color: not this mode. (Two
        // that look the same support it; scoreHypotheses() switches to it.)
        h.alive = false;
        h.dropped = "under this mode " + world_.colors[c].name + " and " + world_.colors[o].name + " would both be " +
                    world_.colors[h.relabel[c]].name + ", but they were learnt as different colors";
      }
  }
  noteSettled(lastTime_);
}

void Planner::scoreHypotheses(const Tick& t) {
  if (state_.phase == PlannerPhase::Learn || state_.phase == PlannerPhase::Validate) return;
  const bool settling = boot_.stage == 3;
  if ((!settling && !localizedWell(1.5)) || loc_.lastSegmentation().empty()) return;
  bool open = false;
  for (const auto& h : boot_.hypotheses) open |= h.alive;
  if (!open) return;
  std::string joined;
  const int joining = hypothesisJoiningLearntColors(world_, models_, boot_.hypotheses, learntRegion_, &joined);
  if (joining >= 0) {
    switchHypothesis(static_cast<size_t>(joining), t.now, joined);
    return;
  }
  const cv::Mat& seg = loc_.lastSegmentation();
  const auto& rc = opt_.robot;
  const int floor = firstColorOf(world_, ObjectKind::Carpet);
  // What the model shows under `pose`: category (0 nothing modelled or a line, 1 floor, 2
  // standing object, unlabelled clutter included) and labelled color + 1, and where the color
  // is the same over 5 x 5 px (away from projected edges, which a small pose error moves).
  struct View {
    cv::Mat category, color, interior;
  };
  const auto project = [&](const Pose2& pose) {
    const ModelProjection mp =
        projectModel(world_, Camera(rc.camera, CameraPose::fromRobot(pose, t.frame.head, rc.head)),
                     /*includeClutter=*/true);
    View v{cv::Mat(mp.regionIds.size(), CV_8UC1, cv::Scalar(0)), cv::Mat(mp.regionIds.size(), CV_8UC1, cv::Scalar(0)),
           cv::Mat()};
    for (int y = 0; y < v.category.rows; ++y)
      for (int x = 0; x < v.category.cols; ++x) {
        const int id = mp.regionIds.at<uint16_t>(y, x);
        if (id == 0) continue;
        const PlacedRegion& r = regions_[id - 1];
        const ObjectKind kind = world_.objects[r.objectIndex].kind;
        v.category.at<uint8_t>(y, x) = kind == ObjectKind::Carpet ? 1 : kind == ObjectKind::Line ? 0 : 2;
        if (world_.objects[r.objectIndex].labelled())
          v.color.at<uint8_t>(y, x) = static_cast<uint8_t>(r.colorIndex + 1);
      }
    cv::Mat lo, hi;
    const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5));
    cv::erode(v.color, lo, k);
    cv::dilate(v.color, hi, k);
    v.interior = lo == hi;
    return v;
  };
  // +1 the pixel agrees with the view, -1 it contradicts it, 0 no evidence. The floor color was
  // learnt without a pose (the same under every hypothesis); a color learnt since the fix is
  // read as relabel[c].
  const auto judge = [&](const View& v, const std::vector<int>* relabel, int y, int x) {
    const int s = seg.at<uint8_t>(y, x), e = v.category.at<uint8_t>(y, x);
    if (s > 0 && learntRegion_[s - 1] >= 0) {
      const int reading = relabel ? (*relabel)[s - 1] : s - 1;
      return reading >= 0 && reading + 1 == v.color.at<uint8_t>(y, x) ? 1 : -1;
    }
    if (e == 1) return s == floor + 1 ? 1 : 0;
    if (e == 2) return s == floor + 1 ? -1 : s == 0 ? 1 : 0;  // floor where something should stand
    return 0;
  };
  // Only the pixels where the two poses predict differently tell them apart.
  const View chosen = project(settling ? sinceFix(boot_.chosenAtFix, boot_.scanPose) : t.est);
  const auto compare = [&](const View& other, const std::vector<int>& relabel, int64_t* ca, int64_t* cd, int64_t* ha,
                           int64_t* hd) {
    for (int y = 0; y < seg.rows; ++y)
      for (int x = 0; x < seg.cols; ++x) {
        if (!chosen.interior.at<uint8_t>(y, x) || !other.interior.at<uint8_t>(y, x)) continue;
        if (chosen.category.at<uint8_t>(y, x) == other.category.at<uint8_t>(y, x) &&
            chosen.color.at<uint8_t>(y, x) == other.color.at<uint8_t>(y, x)) {
          // Same prediction: only a relabelled learnt color can still tell them apart.
          const int s = seg.at<uint8_t>(y, x);
          if (!(s > 0 && learntRegion_[s - 1] >= 0 && relabel[s - 1] != s - 1)) continue;
        }
        const int jc = judge(chosen, nullptr, y, x), jh = judge(other, &relabel, y, x);
        *ca += jc > 0, *cd += jc<0, *ha += jh> 0, *hd += jh < 0;
      }
  };
  const auto rate = [](int64_t a, int64_t d) { return static_cast<double>(d) / static_cast<double>(a + d + 1); };
  for (size_t i = 0; i < boot_.hypotheses.size(); ++i) {
    ModeHypothesis& h = boot_.hypotheses[i];
    if (!h.alive) continue;
    // The chosen mode's evidence against this hypothesis is kept with it (hAgree/hDisagree pairs).
    int64_t ca = 0, cd = 0;
    const Pose2 pose = settling ? sinceFix(h.poseAtFix, boot_.scanPose) : h.toThis.apply(t.est);
    compare(project(pose), h.relabel, &ca, &cd, &h.agree, &h.disagree);
    h.chosenAgree += ca;
    h.chosenDisagree += cd;
    boot_.chosenAgree += ca;
    boot_.chosenDisagree += cd;
    const int64_t nc = h.chosenAgree + h.chosenDisagree, nh = h.agree + h.disagree;
    if (nc < kHypothesisPixels || nh < kHypothesisPixels) continue;
    const double rc0 = rate(h.chosenAgree, h.chosenDisagree), rh = rate(h.agree, h.disagree);
    char why[240];
    // On the pixels where the two predict differently, one contradicted far more often.
    if (h.chosenDisagree > kHypothesisRatio * h.disagree + kHypothesisPixels / 2) {
      std::snprintf(why, sizeof why,
                    "another mode explains the image better (where the two predict differently, %lld judged pixels "
                    "contradict the chosen mode, %lld the other; %.0f%% / %.0f%%)",
                    static_cast<long long>(h.chosenDisagree), static_cast<long long>(h.disagree), 100 * rc0, 100 * rh);
      switchHypothesis(i, t.now, why);
      return;
    }
    if (h.disagree > kHypothesisRatio * h.chosenDisagree + kHypothesisPixels / 2) {
      std::snprintf(why, sizeof why,
                    "where it differs from the chosen mode, %lld judged pixels contradict it, %lld the chosen mode "
                    "(%.0f%% / %.0f%%)",
                    static_cast<long long>(h.disagree), static_cast<long long>(h.chosenDisagree), 100 * rh, 100 * rc0);
      h.alive = false;
      h.dropped = why;
    }
  }
  noteSettled(t.now);
}

void Planner::switchHypothesis(size_t hi, double now, const std::string& why) {
  const ModeHypothesis h = boot_.hypotheses[hi];
  ModeSwitch sw;
  sw.t = now;
  sw.why = why;
  const color::ColorModelSet old = models_;
  // Where each color learnt since the fix really came from under the new mode.
  std::vector<int> target(world_.colors.size(), -1), into(world_.colors.size(), 0);
  for (size_t c = 0; c < learntRegion_.size(); ++c)
    if (learntRegion_[c] >= 0 && h.relabel[c] >= 0) {
      target[c] = h.relabel[c];
      ++into[h.relabel[c]];
    }
  std::vector<int> newRegion(world_.colors.size(), -1);
  std::vector<bool> gained(world_.colors.size(), false), lost(world_.colors.size(), false);
  for (size_t c = 0; c < target.size(); ++c) {
    if (learntRegion_[c] >= 0 && target[c] < 0) {
      lost[c] = true;  // learnt from nothing this mode knows of: forget it
      continue;
    }
    if (target[c] < 0) continue;
    const int tc = target[c];
    const bool bootColor = learntRegion_[tc] < 0 && knownColors()[tc];  // floor or line: learnt without a pose
    if (static_cast<int>(c) == tc) {
      newRegion[c] = mapRegion(world_, regions_, learntRegion_[c], h.toThis);
      continue;
    }
    lost[c] = true;
    if (into[tc] > 1 || bootColor) {
      sw.relearnt.push_back(world_.colors[c].name);  // inconsistent: forget it
      continue;
    }
    models_.at(labelOf(tc)).stats = old.at(labelOf(c)).stats;
    models_.at(labelOf(tc)).enabled = old.at(labelOf(c)).enabled;
    models_.at(labelOf(tc)).valid = old.at(labelOf(c)).valid;
    gained[tc] = true;
    newRegion[tc] = mapRegion(world_, regions_, learntRegion_[c], h.toThis);
    sw.relabelled.push_back(world_.colors[c].name + " -> " + world_.colors[tc].name);
  }
  for (size_t c = 0; c < lost.size(); ++c) {
    if (!lost[c] || gained[c]) continue;
    models_.at(labelOf(static_cast<int>(c))).stats = color::GaussStats();
    models_.at(labelOf(static_cast<int>(c))).enabled = false;
    models_.at(labelOf(static_cast<int>(c))).valid = false;
  }
  for (auto& p : progress_) {
    const size_t c = p.colorIndex;
    if (gained[c]) {
      p.learnt = p.valid = true;
      p.gaveUp = false;
      p.failure.clear();
      const auto q = std::find(state_.queue.begin(), state_.queue.end(), p.colorIndex);
      if (q != state_.queue.end()) state_.queue.erase(q);
    } else if (lost[c]) {
      p.learnt = p.valid = false;
      p.failure = "learnt under a wrong mode: relearning";
      if (std::find(state_.queue.begin(), state_.queue.end(), p.colorIndex) == state_.queue.end())
        state_.queue.push_back(p.colorIndex);
      if (std::find(sw.relearnt.begin(), sw.relearnt.end(), p.name) == sw.relearnt.end()) sw.relearnt.push_back(p.name);
    }
  }
  for (size_t c = 0; c < learntRegion_.size(); ++c)
    if (learntRegion_[c] >= 0 || newRegion[c] >= 0) learntRegion_[c] = newRegion[c];
  // The robot is where the hypothesis said; the chosen mode becomes a hypothesis.
  const Pose2 est = boot_.stage == 3 ? sinceFix(h.poseAtFix, boot_.scanPose) : h.toThis.apply(loc_.estimate());
  loc_.filter().reset(est, 0.05, 0.05);
  const PlaneTransform back = h.toThis.inverse();
  std::vector<ModeHypothesis> hyps;
  ModeHypothesis was;
  was.toThis = back;
  was.poseAtFix = boot_.chosenAtFix;
  boot_.chosenAtFix = h.poseAtFix;
  was.symmetry = h.symmetry;
  was.wasChosen = true;
  hyps.push_back(was);
  for (size_t i = 0; i < boot_.hypotheses.size(); ++i) {
    if (i == hi || !boot_.hypotheses[i].alive) continue;
    ModeHypothesis k = boot_.hypotheses[i];
    // k's pose was k.toThis(old estimate) = k.toThis(back(new estimate)).
    const PlaneTransform& a = back;
    const PlaneTransform& b = k.toThis;
    PlaneTransform ab;
    ab.c = b.c * a.c - b.s * a.s;
    ab.s = b.s * a.c + b.c * a.s;
    ab.dtheta = wrapAngle(a.dtheta + b.dtheta);
    ab.tx = b.c * a.tx - b.s * a.ty + b.tx;
    ab.ty = b.s * a.tx + b.c * a.ty + b.ty;
    k.toThis = ab;
    hyps.push_back(k);
  }
  for (auto& k : hyps) {
    k.agree = k.disagree = k.chosenAgree = k.chosenDisagree = 0;
    k.relabel.assign(world_.colors.size(), -1);
    for (const auto& p : progress_)
      if (p.learnt && learntRegion_[p.colorIndex] < 0) k.relabel[p.colorIndex] = p.colorIndex;
    for (size_t c = 0; c < learntRegion_.size(); ++c) {
      if (learntRegion_[c] < 0) continue;
      const int m = mapRegion(world_, regions_, learntRegion_[c], k.toThis);
      k.relabel[c] = m < 0 ? -1 : regions_[m].colorIndex;
    }
  }
  for (const auto& k : boot_.hypotheses)
    if (!k.alive) hyps.push_back(k);  // kept for the report
  boot_.hypotheses = hyps;
  boot_.chosenAgree = boot_.chosenDisagree = 0;
  // The labels were judged under the old mode.
  std::fill(labelled_.begin(), labelled_.end(), 0);
  std::fill(labelledOnRegion_.begin(), labelledOnRegion_.end(), 0);
  boot_.switches.push_back(sw);
  boot_.settledAt = -1;
  noteSettled(now);
  rebuildMap(now);
  if (boot_.stage == 3) {
    state_.lastEvent = "unknown start: switched mode: " + why;
    return;  // still settling
  }
  // The current turn (if any) was planned under the wrong mode: choose again.
  state_.colorIndex = -1;
  state_.targetRegion = -1;
  state_.path.clear();
  enter(PlannerPhase::SelectColor, "unknown start: switched mode: " + why);
}

}  // namespace cp
