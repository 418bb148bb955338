// The Color space panel's geometry (views/run/colorspace_projection.hpp): projected
// ellipses of 3D covariances, plane coordinates, the fitted box and its ticks.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <random>

#include "chromaplan/util/math.hpp"
#include "chromaplan/views/run/colorspace_projection.hpp"

using namespace cp::views;

namespace {

// A random symmetric positive definite covariance with correlations.
Eigen::Matrix3d randomCovariance(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 10);
  Eigen::Matrix3d a;
  for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = n(rng);
  return a * a.transpose() + Eigen::Matrix3d::Identity();
}

GaussianDisplay gaussian(double y, double cb, double cr, double sd, int samples = 100) {
  GaussianDisplay g;
  g.mean = {y, cb, cr};
  g.var = {sd * sd, sd * sd, sd * sd};
  g.samples = samples;
  return g;
}

}  // namespace

TEST(ProjectionAxes, EachIsAPermutationWithItsKey) {
  for (int i = 0; i < kProjectionCount; ++i) {
    const auto p = static_cast<Projection>(i);
    const ProjectionAxes& a = projectionAxes(p);
    EXPECT_EQ(a.across + a.up + a.normal, 3);
    EXPECT_NE(a.across, a.up);
    EXPECT_EQ(projectionFromKey(a.key), p);
  }
  EXPECT_EQ(projectionAxes(Projection::CbCr).normal, 0);  // Cb-Cr slices along Y
  EXPECT_EQ(projectionAxes(Projection::YCr).normal, 1);
  EXPECT_FALSE(projectionFromKey("crcb"));
  EXPECT_EQ(planePoint(Projection::YCb, 10, 20, 30), (std::array<int, 3>{10, 20, 30}));
  EXPECT_EQ(planePoint(Projection::CbCr, 10, 20, 30), (std::array<int, 3>{30, 10, 20}));
  EXPECT_EQ(planePoint(Projection::YCr, 10, 20, 30), (std::array<int, 3>{10, 30, 20}));
}

TEST(ProjectedEllipse, DiagonalCovarianceGivesAxisAlignedSemiAxes) {
  const Eigen::Vector3d m(100, 120, 140);
  const Eigen::Matrix3d c = Eigen::Vector3d(400, 25, 100).asDiagonal();  // sd 20, 5, 10
  const auto e = projectedEllipse(m, c, Projection::YCr, 2, 360);
  ASSERT_EQ(e.size(), 360u);
  double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
  for (const auto& p : e) {
    minX = std::min(minX, p.x()), maxX = std::max(maxX, p.x());
    minY = std::min(minY, p.y()), maxY = std::max(maxY, p.y());
  }
  EXPECT_NEAR(minX, 100 - 40, 1e-6);  // Y: 2 x 20
  EXPECT_NEAR(maxX, 100 + 40, 1e-6);
  EXPECT_NEAR(minY, 140 - 20, 1e-6);  // Cr: 2 x 10
  EXPECT_NEAR(maxY, 140 + 20, 1e-6);
}

// The outline is the shadow of the 3D ellipsoid: every outline point lies on the marginal
// k-sigma ellipse, and in any direction the outline reaches exactly as far as the
// ellipsoid's surface points, projected, do.
TEST(ProjectedEllipse, IsTheShadowOfTheCorrelatedEllipsoid) {
  std::mt19937 rng(4242);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Matrix3d c = randomCovariance(rng);
    const Eigen::Vector3d m(128, 90, 160);
    const Eigen::Matrix3d l = c.llt().matrixL();
    for (int pi = 0; pi < kProjectionCount; ++pi) {
      const auto p = static_cast<Projection>(pi);
      const ProjectionAxes& a = projectionAxes(p);
      const double k = 3;
      const auto e = projectedEllipse(m, c, p, k, 720);
      Eigen::Matrix2d s;
      s << c(a.across, a.across), c(a.across, a.up), c(a.up, a.across), c(a.up, a.up);
      for (const auto& q : e) {
        const Eigen::Vector2d d = q - Eigen::Vector2d(m[a.across], m[a.up]);
        EXPECT_NEAR(d.dot(s.inverse() * d), k * k, 1e-6);
      }
      for (int dir = 0; dir < 8; ++dir) {
        const double t = cp::kPi * dir / 8;
        const Eigen::Vector2d u(std::cos(t), std::sin(t));
        double outline = -1e9, surface = -1e9;
        for (const auto& q : e) outline = std::max(outline, u.dot(q));
        // Points m + k L s, s on the unit sphere, are the ellipsoid's surface.
        for (int i = 0; i < 200; ++i)
          for (int j = 0; j <= 100; ++j) {
            const double th = 2 * cp::kPi * i / 200, ph = cp::kPi * j / 100;
            const Eigen::Vector3d sph(std::sin(ph) * std::cos(th), std::sin(ph) * std::sin(th), std::cos(ph));
            const Eigen::Vector3d x = m + k * l * sph;
            surface = std::max(surface, u.dot(Eigen::Vector2d(x[a.across], x[a.up])));
          }
        EXPECT_NEAR(outline, surface, 0.05 * std::sqrt(c.trace()));
      }
    }
  }
}

TEST(ProjectedEllipse, SingularCovarianceIsASegment) {
  const Eigen::Matrix3d c = Eigen::Vector3d(0, 16, 0).asDiagonal();
  const auto e = projectedEllipse(Eigen::Vector3d(10, 20, 30), c, Projection::CbCr, 1, 16);
  for (const auto& q : e) {
    EXPECT_NEAR(q.y(), 30, 1e-9);
    EXPECT_LE(std::abs(q.x() - 20), 4 + 1e-9);
  }
}

TEST(DataBox, WholeCubeWithoutData) {
  const auto b = dataBox({}, std::nullopt);
  EXPECT_EQ(b, cp::color::ChannelBox{});
  // Not-learnt Gaussians do not count.
  EXPECT_EQ(dataBox({gaussian(50, 50, 50, 3, 0)}, std::nullopt), cp::color::ChannelBox{});
}

TEST(DataBox, ThreeSigmaAndMapCellsWidenedToMultiplesOf32) {
  // 3 sigma = 15 around (100, 120, 200): Y 85..115, Cb 105..135, Cr 185..215.
  const auto b = dataBox({gaussian(100, 120, 200, 5)}, std::nullopt);
  EXPECT_EQ(b.lo, (std::array<int, 3>{64, 96, 160}));
  EXPECT_EQ(b.hi, (std::array<int, 3>{128, 160, 224}));
  // The map reaches further in Y and to the top of Cr.
  cp::color::ChannelBox cells;
  cells.lo = {20, 110, 190};
  cells.hi = {101, 121, 255};
  const auto c = dataBox({gaussian(100, 120, 200, 5)}, cells);
  EXPECT_EQ(c.lo, (std::array<int, 3>{0, 96, 160}));
  EXPECT_EQ(c.hi, (std::array<int, 3>{128, 160, 255}));
  // Exactly on a multiple: still 32 wide.
  const auto d = dataBox({gaussian(64, 64, 64, 0)}, std::nullopt);
  EXPECT_EQ(d.lo, (std::array<int, 3>{64, 64, 64}));
  EXPECT_EQ(d.hi, (std::array<int, 3>{96, 96, 96}));
  // Far outside the cube: clamped to it.
  const auto e = dataBox({gaussian(250, 5, 128, 40)}, std::nullopt);
  EXPECT_EQ(e.lo[0], 128);
  EXPECT_EQ(e.hi[0], 255);
  EXPECT_EQ(e.lo[1], 0);
}

TEST(Ticks, EveryThirtyTwoAndTheTopOfTheCube) {
  EXPECT_EQ(ticks(0, 255), (std::vector<int>{0, 32, 64, 96, 128, 160, 192, 224, 255}));
  EXPECT_EQ(ticks(64, 128), (std::vector<int>{64, 96, 128}));
  EXPECT_EQ(ticks(70, 100), (std::vector<int>{96}));
  EXPECT_EQ(ticks(224, 255), (std::vector<int>{224, 255}));
}

TEST(DistanceToFit, SphereFillsTheNarrowerAngle) {
  // 90 degrees vertically, square image: the sphere touches the frame at r / sin 45.
  EXPECT_NEAR(distanceToFit(10, 90, 1), 10 * std::sqrt(2.0), 1e-9);
  // A tall image (aspect 0.5): the horizontal angle is the narrower one.
  const double halfH = std::atan(std::tan(cp::kPi / 4) * 0.5);
  EXPECT_NEAR(distanceToFit(10, 90, 0.5), 10 / std::sin(halfH), 1e-9);
  EXPECT_GT(distanceToFit(10, 30, 1), distanceToFit(10, 60, 1));
}
