#include "scaffold/scaffold_timeline.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "robot/camera.hpp"
#include "robot/robot.hpp"
#include "world/constraints.hpp"

namespace cp::views {
namespace {

uint8_t clamp8(double v) { return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }

Pose2 lerp(const Pose2& a, const Pose2& b, double t) {
  double dth = std::remainder(b.theta - a.theta, 2 * M_PI);
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.theta + dth * t};
}

// Sutherland-Hodgman against z >= zNear (camera frame).
std::vector<Eigen::Vector3d> clipNear(const std::vector<Eigen::Vector3d>& poly, double zNear) {
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector3d& a = poly[i];
    const Eigen::Vector3d& b = poly[(i + 1) % poly.size()];
    const bool ina = a.z() >= zNear, inb = b.z() >= zNear;
    if (ina) out.push_back(a);
    if (ina != inb) {
      const double t = (zNear - a.z()) / (b.z() - a.z());
      out.push_back(a + t * (b - a));
    }
  }
  return out;
}

}  // namespace

std::array<uint8_t, 3> rgbToYcbcr(const Rgb& c) {
  const double r = c[0], g = c[1], b = c[2];
  return {clamp8(0.299 * r + 0.587 * g + 0.114 * b), clamp8(128 - 0.168736 * r - 0.331264 * g + 0.5 * b),
          clamp8(128 + 0.5 * r - 0.418688 * g - 0.081312 * b)};
}

Rgb ycbcrToRgb(const std::array<uint8_t, 3>& p) {
  const double y = p[0], cb = p[1] - 128.0, cr = p[2] - 128.0;
  return {clamp8(y + 1.402 * cr), clamp8(y - 0.344136 * cb - 0.714136 * cr), clamp8(y + 1.772 * cb)};
}

void renderPreviewFrame(const World& w, const Pose2& robot, double headTilt, cv::Mat& ycbcr, cv::Mat& labels) {
  const RobotConfig rc;
  HeadAngles head;
  head.tilt = headTilt;
  const Camera cam(rc.camera, CameraPose::fromRobot(robot, head, rc.head));
  const CameraIntrinsics& k = cam.intrinsics();
  ycbcr.create(k.height, k.width, CV_8UC3);
  ycbcr.setTo(cv::Scalar(70, 128, 128));
  labels = cv::Mat::zeros(k.height, k.width, CV_8UC1);
  struct Poly {
    bool ground;
    double depth;
    std::vector<cv::Point> px;
    int color;
  };
  std::vector<Poly> polys;
  const Eigen::Vector3d eye = cam.pose().t;
  for (const PlacedRegion& r : w.placedRegions()) {
    const auto corners = regionCorners(r, eye);
    std::vector<Eigen::Vector3d> cp;
    for (const auto& c : corners) cp.push_back(cam.toCamera(c));
    cp = clipNear(cp, 0.02);
    if (cp.size() < 3) continue;
    Poly p;
    p.ground = std::abs(r.normal.z()) > 0.9 && r.center.z() < 0.01;
    p.depth = 0;
    for (const auto& c : cp) {
      p.depth += c.z() / cp.size();
      p.px.emplace_back(static_cast<int>(std::lround((k.fx() * c.x() / c.z() + k.cx()) * 16)),
                        static_cast<int>(std::lround((k.fy() * c.y() / c.z() + k.cy()) * 16)));
    }
    p.color = r.colorIndex;
    polys.push_back(std::move(p));
  }
  std::stable_sort(polys.begin(), polys.end(), [](const Poly& a, const Poly& b) {
    if (a.ground != b.ground) return a.ground;
    return a.depth > b.depth;
  });
  for (const Poly& p : polys) {
    if (p.color < 0 || p.color >= static_cast<int>(w.colors.size())) continue;
    const auto ycc = rgbToYcbcr(w.colors[p.color].display);
    const bool labelled = !w.colors[p.color].background;
    cv::fillPoly(ycbcr, std::vector<std::vector<cv::Point>>{p.px}, cv::Scalar(ycc[0], ycc[1], ycc[2]), cv::LINE_8, 4);
    cv::fillPoly(labels, std::vector<std::vector<cv::Point>>{p.px}, cv::Scalar(labelled ? p.color + 1 : 0),
                 cv::LINE_8, 4);
  }
  // Vignetting-like darkening of the corners, so the preview does not look like a label image.
  for (int y = 0; y < k.height; ++y)
    for (int x = 0; x < k.width; ++x) {
      const double dx = (x - k.cx()) / k.cx(), dy = (y - k.cy()) / k.cy();
      const double f = 1.0 - 0.25 * std::min(1.0, (dx * dx + dy * dy) / 2);
      auto& px = ycbcr.at<cv::Vec3b>(y, x);
      px[0] = clamp8(px[0] * f);
    }
}

ScaffoldTimeline::ScaffoldTimeline(const World& w, int framesPerLeg) : world_(w), perLeg_(std::max(framesPerLeg, 2)) {
  waypoints_.push_back(w.start);
  targetObject_.push_back(-1);
  colors_ = w.schedule.colors;
  if (colors_.empty())
    for (const auto& c : w.colors)
      if (!c.background) colors_.push_back(c.name);
  for (const std::string& color : colors_) {
    // The first landmark with a region of this color (any object if no landmark has one).
    int obj = -1;
    for (int pass = 0; pass < 2 && obj < 0; ++pass)
      for (int i = 0; i < static_cast<int>(w.objects.size()) && obj < 0; ++i) {
        if (pass == 0 && !w.objects[i].landmark()) continue;
        for (const auto& r : w.objects[i].regions)
          if (r.color == color) obj = i;
      }
    Pose2 p = waypoints_.back();
    if (obj >= 0) {
      if (w.objects[obj].landmark()) {
        p = canonicalViewPose(w, obj);
      } else {
        p = waypoints_.back();  // e.g. carpet/lines: look down where we are
      }
    }
    waypoints_.push_back(p);
    targetObject_.push_back(obj);
  }
  frames_ = static_cast<int>(colors_.size()) * perLeg_ + 1;
}

int ScaffoldTimeline::frameAfterColor(const std::string& color) const {
  for (size_t i = 0; i < colors_.size(); ++i)
    if (colors_[i] == color) return static_cast<int>((i + 1) * perLeg_);
  return -1;
}

RunState ScaffoldTimeline::state(int frame) const {
  frame = std::clamp(frame, 0, frames_ - 1);
  RunState s;
  s.frame = frame;
  s.time = frame / fps();
  const int leg = std::min(frame / perLeg_, static_cast<int>(colors_.size()) - 1);
  const double t = colors_.empty() ? 0.0 : std::min(1.0, (frame - leg * perLeg_) / (0.8 * perLeg_));
  const bool done = frame == frames_ - 1;
  Pose2 robot = world_.start;
  if (!colors_.empty()) {
    robot = lerp(waypoints_[leg], waypoints_[leg + 1], t);
    s.currentColor = colors_[leg];
    s.phase = done ? "finished" : (t < 1.0 ? "walking to target" : "learning");
    s.field.target = waypoints_[leg + 1];
    for (size_t i = leg; i + 1 < waypoints_.size(); ++i)
      if (i == static_cast<size_t>(leg)) {
        s.field.path.emplace_back(robot.x, robot.y);
        s.field.path.emplace_back(waypoints_[i + 1].x, waypoints_[i + 1].y);
      } else {
        s.field.path.emplace_back(waypoints_[i + 1].x, waypoints_[i + 1].y);
      }
  }
  s.field.robot = robot;
  for (int f = 0; f <= frame; f += 5) {
    const int l = std::min(f / perLeg_, static_cast<int>(colors_.size()) - 1);
    const double tt = colors_.empty() ? 0.0 : std::min(1.0, (f - l * perLeg_) / (0.8 * perLeg_));
    s.field.trajectory.push_back(colors_.empty() ? world_.start : lerp(waypoints_[l], waypoints_[l + 1], tt));
  }
  s.field.trajectory.push_back(robot);
  std::mt19937 rng(1234u + static_cast<unsigned>(frame));
  auto unit = [&rng]() { return (rng() & 0xffffff) / double(0x1000000); };
  for (int i = 0; i < 40; ++i) {
    const double r = 0.15 * std::sqrt(unit()), a = 2 * M_PI * unit();
    s.field.particles.push_back({robot.x + r * std::cos(a), robot.y + r * std::sin(a), robot.theta});
  }

  // Gaussians: a color is "learnt" once its leg's walking part is over.
  std::mt19937 srng(99u);
  auto gauss = [&srng, &unit]() {
    (void)unit;
    const double u1 = ((srng() & 0xffffff) + 1) / double(0x1000001), u2 = (srng() & 0xffffff) / double(0x1000000);
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
  };
  s.camera.labelPalette.assign(world_.colors.size() + 1, Rgb{0, 0, 0});
  for (size_t c = 0; c < world_.colors.size(); ++c) s.camera.labelPalette[c + 1] = world_.colors[c].display;
  for (size_t i = 0; i < colors_.size(); ++i) {
    GaussianDisplay g;
    g.name = colors_[i];
    const int ci = world_.colorIndex(colors_[i]);
    if (ci >= 0) g.rgb = world_.colors[ci].display;
    const bool learnt = static_cast<int>(i) < leg || (static_cast<int>(i) == leg && t >= 1.0);
    if (learnt) {
      const auto m = rgbToYcbcr(g.rgb);
      g.mean = {double(m[0]), double(m[1]), double(m[2])};
      g.var = {120.0 + 10 * i, 30.0 + 4 * i, 30.0 + 3 * i};
      g.samples = 400;
      for (int n = 0; n < 150; ++n) {
        ColorSample cs;
        for (int ch = 0; ch < 3; ++ch) cs.ycbcr[ch] = clamp8(g.mean[ch] + std::sqrt(g.var[ch]) * gauss());
        cs.label = static_cast<int>(i);
        s.samples.push_back(cs);
      }
    } else {
      for (int n = 0; n < 300; ++n) gauss();  // keep the sample stream stable per color
    }
    s.gaussians.push_back(g);
  }

  // Camera frame (preview projection) with the expected region of the target.
  renderPreviewFrame(world_, robot, -0.25, s.camera.ycbcr, s.camera.groundTruth);
  s.camera.segmentation = cv::Mat::zeros(s.camera.groundTruth.size(), CV_8UC1);
  for (size_t i = 0; i < s.gaussians.size(); ++i) {
    if (s.gaussians[i].samples <= 0) continue;
    const int ci = world_.colorIndex(s.gaussians[i].name);
    s.camera.segmentation.setTo(ci + 1, s.camera.groundTruth == ci + 1);
  }
  const int obj = targetObject_.size() > static_cast<size_t>(leg + 1) ? targetObject_[leg + 1] : -1;
  if (obj >= 0 && !colors_.empty()) {
    const RobotConfig rc;
    HeadAngles head;
    head.tilt = -0.25;
    const Camera cam(rc.camera, CameraPose::fromRobot(robot, head, rc.head));
    for (int ri = 0; ri < static_cast<int>(world_.objects[obj].regions.size()); ++ri) {
      if (world_.objects[obj].regions[ri].color != colors_[leg]) continue;
      const auto corners = regionCorners(world_.place(obj, ri), cam.pose().t);
      std::array<Eigen::Vector2d, 4> q;
      bool ok = true;
      for (int c = 0; c < 4; ++c) {
        auto p = cam.project(corners[c]);
        if (!p) ok = false;
        else q[c] = *p;
      }
      if (ok) {
        s.camera.expectedRegion = q;
        if (t >= 1.0) {
          double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
          for (auto& p : q) {
            x0 = std::min(x0, p.x()); y0 = std::min(y0, p.y());
            x1 = std::max(x1, p.x()); y1 = std::max(y1, p.y());
          }
          s.camera.foundRegion = cv::Rect(cv::Point(int(x0) + 2, int(y0) + 2), cv::Point(int(x1) - 2, int(y1) - 2));
        }
      }
      break;
    }
  }
  s.camera.caption = "scaffold preview (not the simulator)";
  return s;
}

}  // namespace cp::views
