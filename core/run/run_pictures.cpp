#include "chromaplan/run/run_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "chromaplan/color/file_io.hpp"
#include "chromaplan/color/ycbcr.hpp"

namespace cp {

namespace {

cv::Scalar bgr(const std::array<uint8_t, 3>& rgb) {
  return {double(rgb[2]), double(rgb[1]), double(rgb[0])};
}

std::array<Eigen::Vector3d, 4> corners(const PlacedRegion& r) {
  const Eigen::Vector3d a = r.u * (r.width / 2), b = r.v * (r.height / 2);
  return {r.center - a - b, r.center + a - b, r.center + a + b, r.center - a + b};
}

bool isGround(const PlacedRegion& r) {
  return std::abs(r.normal.z()) > 0.9;
}

}  // namespace

cv::Mat drawTrajectory(const World& world, const LearnRunResult& run, double ppm) {
  const std::vector<PlacedRegion> regions = world.placedRegions();
  double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
  for (const PlacedRegion& r : regions)
    for (const Eigen::Vector3d& c : corners(r)) {
      minX = std::min(minX, c.x()), maxX = std::max(maxX, c.x());
      minY = std::min(minY, c.y()), maxY = std::max(maxY, c.y());
    }
  if (regions.empty()) minX = minY = -1, maxX = maxY = 1;
  const int margin = 20, legendH = 70;
  const int w = static_cast<int>((maxX - minX) * ppm) + 2 * margin;
  const int h = static_cast<int>((maxY - minY) * ppm) + 2 * margin + legendH;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(235, 235, 235));
  auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround((x - minX) * ppm)) + margin,
                     static_cast<int>(std::lround((maxY - y) * ppm)) + margin + legendH);
  };
  auto colorOf = [&](int ci) {
    return ci >= 0 && ci < static_cast<int>(world.colors.size()) ? bgr(world.colors[ci].display)
                                                                 : cv::Scalar(150, 150, 150);
  };
  // Ground first (largest first, so lines lie on the carpet), then upright regions as footprints.
  std::vector<const PlacedRegion*> ground, upright;
  for (const PlacedRegion& r : regions) (isGround(r) ? ground : upright).push_back(&r);
  std::stable_sort(ground.begin(), ground.end(), [](const PlacedRegion* a, const PlacedRegion* b) {
    return a->width * a->height > b->width * b->height;
  });
  for (const PlacedRegion* r : ground) {
    std::vector<cv::Point> poly;
    for (const Eigen::Vector3d& c : corners(*r)) poly.push_back(px(c.x(), c.y()));
    cv::fillConvexPoly(img, poly, colorOf(r->colorIndex), cv::LINE_AA);
  }
  for (const PlacedRegion* r : upright) {
    const auto c = corners(*r);
    cv::line(img, px(c[0].x(), c[0].y()), px(c[1].x(), c[1].y()), colorOf(r->colorIndex), 4, cv::LINE_AA);
    cv::line(img, px(c[0].x(), c[0].y()), px(c[1].x(), c[1].y()), cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  }
  // A 0.5 m grid for scale.
  for (double x = std::ceil(minX * 2) / 2; x <= maxX; x += 0.5)
    cv::line(img, px(x, minY), px(x, maxY), cv::Scalar(200, 200, 200), 1);
  for (double y = std::ceil(minY * 2) / 2; y <= maxY; y += 0.5)
    cv::line(img, px(minX, y), px(maxX, y), cv::Scalar(200, 200, 200), 1);

  auto path = [&](auto pick, const cv::Scalar& c, int thick) {
    std::vector<cv::Point> pts;
    for (const TrajectoryPoint& t : run.trajectory) {
      const Pose2& p = pick(t);
      pts.push_back(px(p.x, p.y));
    }
    if (pts.size() >= 2) cv::polylines(img, pts, false, c, thick, cv::LINE_AA);
  };
  const cv::Scalar odoC(130, 130, 130), estC(200, 90, 20), trueC(0, 0, 0);
  path([](const TrajectoryPoint& t) -> const Pose2& { return t.odometry; }, odoC, 1);
  path([](const TrajectoryPoint& t) -> const Pose2& { return t.estimate; }, estC, 2);
  path([](const TrajectoryPoint& t) -> const Pose2& { return t.truth; }, trueC, 2);
  // View poses the planner chose: the target pose of each walk to a view.
  for (const PlanEvent& e : run.plan) {
    if (e.phase != "walk" || e.target.empty()) continue;
    const cv::Point a = px(e.targetPose.x, e.targetPose.y);
    const cv::Point b =
        px(e.targetPose.x + 0.25 * std::cos(e.targetPose.theta), e.targetPose.y + 0.25 * std::sin(e.targetPose.theta));
    cv::arrowedLine(img, a, b, cv::Scalar(0, 0, 200), 2, cv::LINE_AA, 0, 0.3);
  }
  // Where each color was learnt: the true pose at its last learn event.
  for (const PlanEvent& e : run.plan) {
    if (e.phase != "learn" || run.trajectory.empty()) continue;
    const int ci = world.colorIndex(e.color);
    const auto it = std::min_element(
        run.trajectory.begin(), run.trajectory.end(),
        [&](const TrajectoryPoint& a, const TrajectoryPoint& b) { return std::abs(a.t - e.t) < std::abs(b.t - e.t); });
    const cv::Point c = px(it->truth.x, it->truth.y);
    cv::circle(img, c, 9, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::circle(img, c, 9, colorOf(ci), 2, cv::LINE_AA);
  }
  // Legend.
  cv::rectangle(img, cv::Rect(0, 0, w, legendH), cv::Scalar(255, 255, 255), cv::FILLED);
  int x = 10;
  auto item = [&](const std::string& text, auto drawSwatch) {
    drawSwatch(cv::Point(x, 22));
    cv::putText(img, text, cv::Point(x + 30, 27), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    x += 30 + 9 * static_cast<int>(text.size()) + 15;
  };
  item("true", [&](cv::Point p) { cv::line(img, p, p + cv::Point(24, 0), trueC, 2); });
  item("estimated", [&](cv::Point p) { cv::line(img, p, p + cv::Point(24, 0), estC, 2); });
  item("odometry", [&](cv::Point p) { cv::line(img, p, p + cv::Point(24, 0), odoC, 1); });
  item("view pose", [&](cv::Point p) {
    cv::arrowedLine(img, p, p + cv::Point(24, 0), cv::Scalar(0, 0, 200), 2, cv::LINE_AA, 0, 0.3);
  });
  item("learnt here", [&](cv::Point p) { cv::circle(img, p + cv::Point(12, 0), 8, cv::Scalar(0, 0, 0), 2); });
  char scale[80];
  std::snprintf(scale, sizeof scale, "grid 0.5 m; %s, robot time %.0f s, %s", world.name.c_str(), run.robotTime,
                run.success ? "every color learnt" : "incomplete");
  cv::putText(img, scale, cv::Point(10, 55), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  return img;
}

void LearntFrameRecorder::onFrame(const Frame& frame, const Planner& planner) {
  const PlannerState& s = planner.state();
  if (s.learnCount != lastLearnCount_ && s.colorIndex >= 0 && !frame.image.empty() && !s.candidate.mask.empty()) {
    Shot& shot = shots_[s.colorIndex];
    shot.ycbcr = frame.image.clone();
    shot.mask = s.candidate.mask.clone();
    shot.t = frame.timestamp;
  }
  lastLearnCount_ = s.learnCount;
}

cv::Mat drawLearntFrame(const cv::Mat& ycbcr, const cv::Mat& mask, const std::array<uint8_t, 3>& display,
                        const std::string& caption, int scale) {
  cv::Mat big, bigMask;
  cv::resize(color::ycbcrToBgr(ycbcr), big, cv::Size(), scale, scale, cv::INTER_NEAREST);
  cv::resize(mask, bigMask, cv::Size(), scale, scale, cv::INTER_NEAREST);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(bigMask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::drawContours(big, contours, -1, cv::Scalar(0, 0, 0), 3, cv::LINE_8);
  cv::drawContours(big, contours, -1, bgr(display), 1, cv::LINE_8);
  cv::Mat out(big.rows + 24, big.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  big.copyTo(out(cv::Rect(0, 24, big.cols, big.rows)));
  cv::putText(out, caption, cv::Point(6, 17), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return out;
}

std::string learntFrameFileName(const std::string& colorName) {
  std::string n;
  for (char c : colorName) n += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
  return "learnt_" + n + ".png";
}

std::vector<std::string> writeRunPictures(const std::string& dir, const World& world, const LearnRunResult& run,
                                          const LearntFrameRecorder& shots) {
  std::vector<std::string> out = {"trajectory.png"};
  color::writeImageFile(dir + "/trajectory.png", drawTrajectory(world, run));
  for (const ColorProgress& c : run.colors) {
    if (!c.learnt) continue;
    const auto it = shots.shots().find(c.colorIndex);
    if (it == shots.shots().end()) continue;
    char caption[120];
    std::snprintf(caption, sizeof caption, "%s at t = %.1f s: accepted pixels outlined", c.name.c_str(), it->second.t);
    const std::string name = learntFrameFileName(c.name);
    color::writeImageFile(dir + "/" + name, drawLearntFrame(it->second.ycbcr, it->second.mask,
                                                            world.colors[c.colorIndex].display, caption));
    out.push_back(name);
  }
  return out;
}

}  // namespace cp
