// Camera projection and the robot motion model.
#include <gtest/gtest.h>

#include <cmath>

#include "chromaplan/robot/camera.hpp"
#include "chromaplan/robot/robot.hpp"

TEST(Camera, ErS7Intrinsics) {
  cp::CameraIntrinsics k;
  EXPECT_EQ(k.width, 208);
  EXPECT_EQ(k.height, 160);
  // A point on the edge of the horizontal field of view lands on the image border.
  EXPECT_NEAR(k.fx() * std::tan(k.hfov / 2), 104.0, 1e-9);
  EXPECT_NEAR(k.fy() * std::tan(k.vfov / 2), 80.0, 1e-9);
}

TEST(Camera, KnownPointLandsOnExpectedPixel) {
  cp::Pose2 robot{0, 0, 0};
  cp::HeadGeometry geo;
  cp::Camera cam(cp::CameraIntrinsics{}, cp::CameraPose::fromRobot(robot, {}, geo));
  const Eigen::Vector3d c = cam.pose().t;
  // Straight ahead at camera height: the principal point.
  auto p = cam.project(c + Eigen::Vector3d(2.0, 0, 0));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 104.0, 1e-9);
  EXPECT_NEAR(p->y(), 80.0, 1e-9);
  // 0.5 m to the left at 2 m: left of centre by fx * 0.25.
  p = cam.project(c + Eigen::Vector3d(2.0, 0.5, 0));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 104.0 - cam.intrinsics().fx() * 0.25, 1e-9);
  // 0.2 m below: lower in the image (y grows downwards).
  p = cam.project(c + Eigen::Vector3d(2.0, 0, -0.2));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->y(), 80.0 + cam.intrinsics().fy() * 0.1, 1e-9);
  // Behind the camera: no projection.
  EXPECT_FALSE(cam.project(c - Eigen::Vector3d(1, 0, 0)));
}

TEST(Camera, HeadPanAndTiltRotateTheView) {
  cp::HeadGeometry geo;
  cp::HeadAngles head{M_PI / 2, -0.3};
  cp::Camera cam(cp::CameraIntrinsics{}, cp::CameraPose::fromRobot({1, 2, 0}, head, geo));
  // Looking left (+y) and down: a point along the optical axis projects to the centre.
  Eigen::Vector3d axis = cam.pose().R.col(2);
  EXPECT_NEAR(axis.x(), 0, 1e-9);
  EXPECT_GT(axis.y(), 0.9);
  EXPECT_LT(axis.z(), -0.2);
  auto p = cam.project(cam.pose().t + 1.5 * axis);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 104, 1e-9);
  EXPECT_NEAR(p->y(), 80, 1e-9);
  // ray() inverts project().
  Eigen::Vector3d r = cam.ray(30.5, 120.25);
  auto q = cam.project(cam.pose().t + 3.0 * r);
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->x(), 30.5, 1e-9);
  EXPECT_NEAR(q->y(), 120.25, 1e-9);
}

TEST(Robot, VelocityLimitsAndOdometry) {
  cp::RobotConfig cfg;
  cfg.slipTranslation = cfg.slipRotation = cfg.slipRotPerMetre = cfg.slipEventRate = 0;
  cp::RobotModel r(cfg, {0, 0, 0});
  std::mt19937_64 rng(1);
  cp::WalkCommand cmd;
  cmd.forward = 5.0;  // far above the limit
  for (int i = 0; i < 30; ++i) r.step(cmd, 1.0 / 30, rng);
  EXPECT_NEAR(r.truePose().x, cfg.maxForward, 1e-9);
  EXPECT_NEAR(r.odometryPose().x, r.truePose().x, 1e-12);
}

TEST(Robot, SlippageGrowsWithMotionAndIsSeeded) {
  cp::RobotConfig cfg;
  auto run = [&](uint64_t seed, double fwd) {
    cp::RobotModel r(cfg, {0, 0, 0});
    std::mt19937_64 rng(seed);
    cp::WalkCommand cmd;
    cmd.forward = fwd;
    for (int i = 0; i < 300; ++i) r.step(cmd, 1.0 / 30, rng);
    return r;
  };
  cp::RobotModel a = run(7, 0.3), b = run(7, 0.3), still = run(7, 0.0);
  EXPECT_EQ(a.truePose().x, b.truePose().x);
  EXPECT_EQ(a.truePose().theta, b.truePose().theta);
  // Standing still: no slip at all.
  EXPECT_EQ(still.truePose().x, 0.0);
  // Over many seeds the true pose departs from odometry, on average by a few cm.
  double err = 0;
  for (uint64_t s = 0; s < 40; ++s) {
    cp::RobotModel r = run(s, 0.3);
    err += std::hypot(r.truePose().x - r.odometryPose().x, r.truePose().y - r.odometryPose().y);
  }
  err /= 40;
  EXPECT_GT(err, 0.02);
  EXPECT_LT(err, 0.5);
}
