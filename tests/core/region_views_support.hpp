// Test support: how well a color map labels every region of one color in fresh
// standing views rendered from ground truth (1.0 and 1.6 m away, 0.4 rad either side
// of the direction towards the field centre, the head turned off the region both ways
// so that it lies towards each corner of the image).
#pragma once

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "chromaplan/color/segment.hpp"
#include "chromaplan/robot/robot.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/collision.hpp"

namespace cp::test {

struct Counts {
  int64_t core = 0, coreHit = 0;      // the color's eroded true pixels, and those labelled with it
  int64_t labelled = 0, correct = 0;  // pixels labelled with the color, and those truly it
};

// Views of every region of `color` from 1.0 and 1.6 m, at bearings 0.4 rad either side of
// the direction towards the field centre, with the head turned `pan` and `tilt` rad off
// looking at it, both ways, so that the region lies towards each corner of the image.
inline Counts offCentreViews(const cp::World& w, const cp::color::ColorMap& map, const std::string& color,
                             double panOff, double tiltOff) {
  const int ci = w.colorIndex(color);
  const cp::RobotConfig rc;
  const cp::BodyCollider body(w, rc.body);
  const cp::CameraSimulator sim(w, w.illuminations.front());
  const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  Counts n;
  uint64_t frame = 1;
  for (const cp::PlacedRegion& r : w.placedRegions()) {
    if (r.colorIndex != ci) continue;
    const double towardsCentre = std::atan2(-r.center.y(), -r.center.x());
    for (double d : {1.0, 1.6})
      for (double off : {-0.4, 0.4}) {
        const double a = towardsCentre + off;
        const cp::Pose2 pose{r.center.x() + d * std::cos(a), r.center.y() + d * std::sin(a),
                             cp::wrapAngle(a + cp::kPi)};
        if (body.collides(pose)) continue;
        const double tilt = std::atan2(r.center.z() - rc.head.neckHeight, d);
        for (double pan : {-panOff, panOff})
          for (double dt : {-tiltOff, tiltOff}) {
            const cp::Camera cam(rc.camera, cp::CameraPose::fromRobot(pose, cp::HeadAngles{pan, tilt + dt}, rc.head));
            cv::Mat ycc, labels, seg, truth, core;
            sim.render(cam, cp::CameraMotion{}, frame++, ycc, &labels);
            cp::color::segment(map, ycc, seg);
            truth = labels == ci + 1;
            cv::erode(truth, core, k3);
            const cv::Mat mine = seg == ci + 1;
            n.core += cv::countNonZero(core);
            n.coreHit += cv::countNonZero(core & mine);
            n.labelled += cv::countNonZero(mine);
            n.correct += cv::countNonZero(mine & truth);
          }
      }
  }
  return n;
}

}  // namespace cp::test
