// Camera simulator: geometry (projection, footprints, occlusion, ground layers),
// determinism, illumination, vignetting, clutter/room labels, fast vs reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "chromaplan/robot/camera.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/sim/sim_worlds.hpp"
#include "chromaplan/util/math.hpp"

using namespace cp;

namespace {

using cp::kPi;

SimulatorConfig cleanConfig() {
  SimulatorConfig c;
  c.noiseSigmaY = c.noiseSigmaC = 0;
  c.vignetting = 0;
  c.vignetteChromaShift = 0;
  c.clutter = false;
  return c;
}

Illumination ambientOnly(double ambient = 0.8, double kelvin = 6500) {
  Illumination il;
  il.ambient = ambient;
  il.ambientTemperature = kelvin;
  return il;
}

World baseWorld() {
  World w;
  sim::addColor(w, "white", {0.82, 0.82, 0.80});
  sim::addColor(w, "green", {0.10, 0.36, 0.12});
  sim::addColor(w, "yellow", {0.80, 0.68, 0.08});
  sim::addColor(w, "blue", {0.06, 0.22, 0.62});
  sim::addColor(w, "pink", {0.88, 0.30, 0.50});
  sim::addColor(w, "grey", {0.5, 0.5, 0.5});
  sim::addColor(w, "orange_poster", {0.85, 0.42, 0.10}, true);
  return w;
}

// A vertical panel facing -x (towards a camera at the origin looking along +x).
void addPanel(World& w, const std::string& color, double x, double y, double z, double width, double height,
              double yaw = 0, ObjectKind kind = ObjectKind::Panel) {
  sim::addRegionObject(w, kind, color + std::to_string(w.objects.size()), color, {x, y, kPi}, {0, 0, z}, width, height,
                       0, yaw);
}

Camera eyeCamera(double z = 0.3, double pitch = 0, double yaw = 0) {
  return Camera(CameraIntrinsics{}, CameraPose::fromEuler({0, 0, z}, yaw, pitch, 0));
}

uint8_t labelOf(const World& w, const std::string& color) {
  return static_cast<uint8_t>(w.colorIndex(color) + 1);
}

}  // namespace

TEST(SimGeometry, KnownPointLandsOnAnalyticPixel) {
  const Camera cam = eyeCamera(0.2);
  const CameraIntrinsics k;
  // 2 m ahead, 0.5 m to the left, 0.3 m above the lens: camera x = -0.5, y = -0.3, z = 2.
  const auto px = cam.project({2.0, 0.5, 0.5});
  ASSERT_TRUE(px.has_value());
  EXPECT_NEAR(px->x(), 104.0 - k.fx() * 0.25, 1e-9);
  EXPECT_NEAR(px->y(), 80.0 - k.fy() * 0.15, 1e-9);
  EXPECT_NEAR(k.fx(), 104.0 / std::tan(56.9 / 2 * kPi / 180), 1e-9);
  EXPECT_FALSE(cam.project({-1.0, 0, 0.2}).has_value());
}

TEST(SimGeometry, SmallRegionLabelCentroidMatchesProjection) {
  World w = baseWorld();
  addPanel(w, "pink", 2.0, 0.31, 0.43, 0.08, 0.08);
  const CameraSimulator sim(w, ambientOnly(), cleanConfig());
  const Camera cam = eyeCamera(0.3);
  cv::Mat img, lab;
  sim.render(cam, {}, 1, img, &lab);
  const cv::Mat mask = lab == labelOf(w, "pink");
  const cv::Moments mo = cv::moments(mask, true);
  ASSERT_GT(mo.m00, 10);
  // Pixel (i,j) covers [i,i+1): its centre is i+0.5.
  const double cx = mo.m10 / mo.m00 + 0.5, cy = mo.m01 / mo.m00 + 0.5;
  const auto p = cam.project({2.0, 0.31, 0.43});
  ASSERT_TRUE(p);
  EXPECT_NEAR(cx, p->x(), 0.5);
  EXPECT_NEAR(cy, p->y(), 0.5);
  // High contrast: the panel is much brighter/pinker than the empty (black) surround.
  const cv::Vec3b c = img.at<cv::Vec3b>(static_cast<int>(p->y()), static_cast<int>(p->x()));
  EXPECT_GT(c[0], 100);
  EXPECT_GT(c[2], 150);
}

TEST(SimGeometry, FootprintMatchesProjectedPolygon) {
  World w = baseWorld();
  addPanel(w, "yellow", 2.0, -0.2, 0.35, 0.6, 0.4, 0.5);
  const CameraSimulator sim(w, ambientOnly(), cleanConfig());
  const Camera cam = eyeCamera(0.25, -0.05, 0.05);
  cv::Mat img, lab;
  sim.render(cam, {}, 3, img, &lab);
  const PlacedRegion pr = w.place(0, 0);
  std::vector<cv::Point2f> poly;
  for (const auto& c : regionCorners(pr, cam.pose().t)) {
    const auto p = cam.project(c);
    ASSERT_TRUE(p);
    poly.emplace_back(static_cast<float>(p->x()), static_cast<float>(p->y()));
  }
  int inter = 0, uni = 0, mismatch = 0, farMismatch = 0;
  const uint8_t L = labelOf(w, "yellow");
  for (int y = 0; y < lab.rows; ++y)
    for (int x = 0; x < lab.cols; ++x) {
      const double d = cv::pointPolygonTest(poly, cv::Point2f(x + 0.5f, y + 0.5f), true);
      const bool inPoly = d > 0, inLab = lab.at<uint8_t>(y, x) == L;
      inter += inPoly && inLab;
      uni += inPoly || inLab;
      if (inPoly != inLab) {
        ++mismatch;
        if (std::abs(d) > 1.0) ++farMismatch;
      }
    }
  ASSERT_GT(uni, 1500);  // mid-size: a few thousand pixels
  EXPECT_GE(static_cast<double>(inter) / uni, 0.95);
  EXPECT_EQ(farMismatch, 0) << mismatch << " mismatches";
}

TEST(SimGeometry, NearerRegionHidesFartherOne) {
  World w = baseWorld();
  addPanel(w, "yellow", 3.0, 0, 0.3, 0.6, 0.4);  // far, big
  addPanel(w, "blue", 1.5, 0, 0.3, 0.1, 0.1);    // near, small, in front
  // Insert order reversed too: depth, not drawing order, decides.
  World w2 = baseWorld();
  addPanel(w2, "blue", 1.5, 0, 0.3, 0.1, 0.1);
  addPanel(w2, "yellow", 3.0, 0, 0.3, 0.6, 0.4);
  for (const World* wp : {&w, &w2}) {
    const CameraSimulator sim(*wp, ambientOnly(), cleanConfig());
    cv::Mat img, lab;
    sim.render(eyeCamera(0.3), {}, 1, img, &lab);
    EXPECT_EQ(lab.at<uint8_t>(80, 104), labelOf(*wp, "blue"));
    EXPECT_EQ(lab.at<uint8_t>(80, 104 + 12), labelOf(*wp, "yellow"));
  }
}

TEST(SimGeometry, LinesOverCarpetGetLineLabel) {
  World w = baseWorld();
  sim::addRegionObject(w, ObjectKind::Carpet, "carpet", "green", {}, {0, 0, 0}, 4, 6, kPi / 2);
  // Lines along y (20 cm wide so they cover whole pixels even from a 5 cm high
  // camera) at x = 0.6 (z = 2 mm) and x = 1.0 (z = 1 mm).
  sim::addRegionObject(w, ObjectKind::Line, "l1", "white", {}, {0.6, 0, 0.002}, 2.0, 0.2, kPi / 2);
  sim::addRegionObject(w, ObjectKind::Line, "l2", "white", {}, {1.0, 0, 0.001}, 2.0, 0.2, kPi / 2);
  for (double camZ : {0.2, 0.05}) {
    const Camera cam(CameraIntrinsics{}, CameraPose::fromEuler({0, 0, camZ}, 0, -std::atan2(camZ, 1.5), 0));
    const CameraSimulator sim(w, ambientOnly(), cleanConfig());
    cv::Mat img, lab;
    sim.render(cam, {}, 1, img, &lab);
    for (double x : {0.6, 1.0}) {
      const auto p = cam.project({x, 0, 0});
      ASSERT_TRUE(p);
      const int row = static_cast<int>(p->y()), col = static_cast<int>(p->x());
      EXPECT_EQ(lab.at<uint8_t>(row, col), labelOf(w, "white")) << "camZ " << camZ << " x " << x;
      EXPECT_GT(img.at<cv::Vec3b>(row, col)[0], 150);
    }
    // Carpet elsewhere.
    const auto q = cam.project({0.8, 0.3, 0});
    ASSERT_TRUE(q);
    EXPECT_EQ(lab.at<uint8_t>(static_cast<int>(q->y()), static_cast<int>(q->x())), labelOf(w, "green"));
  }
}

TEST(SimDeterminism, SameSeedSameBytesDifferentSeedNoiseOnly) {
  const World w = sim::makeSoccerWorld();
  const CameraSimulator sim(w, w.illuminations.front());
  const Camera cam(CameraIntrinsics{}, CameraPose::fromRobot({-1, 0.3, 0.2}, {0.2, -0.2}, HeadGeometry{}));
  CameraMotion mo;
  mo.walking = true;
  mo.gaitPhase = 0.3;
  mo.turn = 0.8;
  cv::Mat a, la, b, lb, c, lc, d, ld;
  sim.render(cam, mo, 42, a, &la);
  sim.render(cam, mo, 42, b, &lb);
  std::thread t([&] { sim.render(cam, mo, 42, d, &ld); });
  t.join();
  sim.render(cam, mo, 43, c, &lc);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(la, lb, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(a, d, cv::NORM_INF), 0);    // other thread, same bytes
  EXPECT_EQ(cv::norm(la, lc, cv::NORM_INF), 0);  // labels do not depend on the seed
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0);
  // Differences are sensor noise: small on average, zero-mean.
  cv::Mat ai, ci;
  a.convertTo(ai, CV_32FC3);
  c.convertTo(ci, CV_32FC3);
  const cv::Scalar meanDiff = cv::mean(ai - ci);
  cv::Mat absd;
  cv::absdiff(ai, ci, absd);
  const cv::Scalar mad = cv::mean(absd);
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_LT(std::abs(meanDiff[ch]), 0.3);
    EXPECT_GT(mad[ch], 1.0);
    EXPECT_LT(mad[ch], 6.0);
  }
}

namespace {
cv::Scalar meanOver(const cv::Mat& img, const cv::Rect& r) {
  return cv::mean(img(r));
}
}  // namespace

TEST(SimIllumination, BrighterLightRaisesY) {
  World w = baseWorld();
  addPanel(w, "grey", 1.0, 0, 0.3, 1.0, 0.8);
  Illumination dim = ambientOnly(0.3), bright = ambientOnly(0.3);
  Light l;
  l.position = {0.2, 0, 0.5};
  l.intensity = 0.2;
  dim.lights = {l};
  l.intensity = 1.5;
  bright.lights = {l};
  cv::Mat a, b;
  CameraSimulator(w, dim, cleanConfig()).render(eyeCamera(), {}, 1, a, nullptr);
  CameraSimulator(w, bright, cleanConfig()).render(eyeCamera(), {}, 1, b, nullptr);
  const cv::Rect c(84, 60, 40, 40);
  EXPECT_GT(meanOver(b, c)[0], meanOver(a, c)[0] + 20);
  // Overall intensity too.
  Illumination more = dim;
  more.intensity = 1.5;
  cv::Mat m;
  CameraSimulator(w, more, cleanConfig()).render(eyeCamera(), {}, 1, m, nullptr);
  EXPECT_GT(meanOver(m, c)[0], meanOver(a, c)[0] + 10);
}

TEST(SimIllumination, ColourTemperatureShiftsChroma) {
  World w = baseWorld();
  addPanel(w, "white", 1.0, 0, 0.3, 1.0, 0.8);
  cv::Mat warm, cool, neutral;
  CameraSimulator(w, ambientOnly(0.6, 3000), cleanConfig()).render(eyeCamera(), {}, 1, warm, nullptr);
  CameraSimulator(w, ambientOnly(0.6, 9000), cleanConfig()).render(eyeCamera(), {}, 1, cool, nullptr);
  CameraSimulator(w, ambientOnly(0.6, 6500), cleanConfig()).render(eyeCamera(), {}, 1, neutral, nullptr);
  const cv::Rect c(84, 60, 40, 40);
  const cv::Scalar mw = meanOver(warm, c), mc = meanOver(cool, c), mn = meanOver(neutral, c);
  // Warm light: redder (Cr up), less blue (Cb down); cool light the opposite.
  EXPECT_GT(mw[2], mn[2] + 5);
  EXPECT_LT(mw[1], mn[1] - 5);
  EXPECT_LT(mc[2], mn[2] - 2);
  EXPECT_GT(mc[1], mn[1] + 2);
  // Neutral white point: near-grey white.
  EXPECT_NEAR(mn[1], 128, 3);
  EXPECT_NEAR(mn[2], 128, 3);
  // Luminance roughly preserved (the conversion is luminance-normalised).
  EXPECT_NEAR(mw[0], mn[0], 12);
  const Eigen::Vector3d k = kelvinToRgb(6500, 6500);
  EXPECT_NEAR(k.x(), 1, 1e-12);
  EXPECT_GT(kelvinToRgb(3000).x(), kelvinToRgb(3000).z());
}

TEST(SimIllumination, VignettingDarkensAndBluesCorners) {
  World w = baseWorld();
  addPanel(w, "grey", 0.5, 0, 0.3, 3.0, 3.0);  // fills the view
  SimulatorConfig cfg = cleanConfig();
  cfg.vignetting = 0.45;
  cfg.vignetteChromaShift = 10;
  cv::Mat img;
  CameraSimulator(w, ambientOnly(0.8), cfg).render(eyeCamera(), {}, 1, img, nullptr);
  const cv::Scalar centre = meanOver(img, cv::Rect(94, 70, 20, 20));
  for (const cv::Rect& r :
       {cv::Rect(0, 0, 8, 8), cv::Rect(200, 0, 8, 8), cv::Rect(0, 152, 8, 8), cv::Rect(200, 152, 8, 8)}) {
    const cv::Scalar k = meanOver(img, r);
    EXPECT_LT(k[0], centre[0] * 0.7);  // ~45% darker at the very corner
    EXPECT_GT(k[1], centre[1] + 5);    // Cb up
    EXPECT_LT(k[2], centre[2] - 5);    // Cr down
  }
  // Without vignetting the surface is uniform.
  cv::Mat flat;
  CameraSimulator(w, ambientOnly(0.8), cleanConfig()).render(eyeCamera(), {}, 1, flat, nullptr);
  EXPECT_NEAR(meanOver(flat, cv::Rect(0, 0, 8, 8))[0], meanOver(flat, cv::Rect(94, 70, 20, 20))[0], 2);
}

TEST(SimClutter, ClutterAndRoomAreLabelZeroButRendered) {
  World w = baseWorld();
  sim::addRegionObject(w, ObjectKind::Carpet, "carpet", "green", {}, {0, 0, 0}, 3, 4, kPi / 2);
  // Wall at x = 2 (white, labelled), 10 cm high, facing the camera.
  addPanel(w, "white", 2.0, 0, 0.05, 3.0, 0.1, 0, ObjectKind::Border);
  // Clutter beyond the wall: an orange poster (background palette entry) and a
  // clutter object with a model colour (clutter is never labelled).
  addPanel(w, "orange_poster", 3.0, 0.6, 0.5, 0.6, 0.5, 0, ObjectKind::Clutter);
  addPanel(w, "pink", 3.0, -0.6, 0.5, 0.4, 0.4, 0, ObjectKind::Clutter);
  SimulatorConfig cfg = cleanConfig();
  cfg.clutter = true;
  const CameraSimulator sim(w, ambientOnly(0.7), cfg);
  const Camera cam = eyeCamera(0.2, 0.1);
  cv::Mat img, lab;
  sim.render(cam, {}, 1, img, &lab);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(3.0, 0.6, 0.5), Eigen::Vector3d(3.0, -0.6, 0.5)}) {
    const auto q = cam.project(p);
    ASSERT_TRUE(q);
    const int r = static_cast<int>(q->y()), c = static_cast<int>(q->x());
    EXPECT_EQ(lab.at<uint8_t>(r, c), 0);
    EXPECT_GT(img.at<cv::Vec3b>(r, c)[0], 60);
  }
  // The orange poster looks orange (Cr well above neutral).
  const auto qp = cam.project({3.0, 0.6, 0.5});
  EXPECT_GT(img.at<cv::Vec3b>(static_cast<int>(qp->y()), static_cast<int>(qp->x()))[2], 150);
  // Above the wall: the room, label 0, never empty.
  const auto top = cam.project({2.0, 0, 0.1});
  ASSERT_TRUE(top);
  int roomPixels = 0;
  for (int r = 0; r < static_cast<int>(top->y()) - 2; ++r)
    for (int c = 0; c < lab.cols; ++c) {
      EXPECT_EQ(lab.at<uint8_t>(r, c) == labelOf(w, "white"), false);
      if (lab.at<uint8_t>(r, c) == 0) {
        ++roomPixels;
        EXPECT_GT(img.at<cv::Vec3b>(r, c)[0], 30) << r << "," << c;
      }
    }
  EXPECT_GT(roomPixels, 1000);
  // The wall itself is labelled white.
  const auto wall = cam.project({2.0, 0.0, 0.05});
  EXPECT_EQ(lab.at<uint8_t>(static_cast<int>(wall->y()), static_cast<int>(wall->x())), labelOf(w, "white"));
  // With clutter off, those pixels are empty (black) instead.
  cv::Mat img2, lab2;
  CameraSimulator(w, ambientOnly(0.7), cleanConfig()).render(cam, {}, 1, img2, &lab2);
  EXPECT_LT(img2.at<cv::Vec3b>(2, 104)[0], 5);
}

TEST(SimMotion, GaitJitterAndBlur) {
  const World w = sim::makeSoccerWorld();
  const CameraSimulator sim(w, w.illuminations.front());
  const Camera cam(CameraIntrinsics{}, CameraPose::fromRobot({-1.5, 0, 0}, {0, -0.1}, HeadGeometry{}));
  CameraMotion still, walk, turn;
  walk.walking = true;
  walk.gaitPhase = 0.125;
  turn.turn = 1.2;
  turn.headPanRate = 1.0;
  const Camera j = sim.jitteredCamera(cam, walk);
  EXPECT_GT((j.pose().R - cam.pose().R).norm(), 1e-3);
  EXPECT_EQ((sim.jitteredCamera(cam, still).pose().R - cam.pose().R).norm(), 0);
  EXPECT_GT(sim.blurPixels(cam, turn), 3.0);
  EXPECT_LT(sim.blurPixels(cam, turn), 8.0);
  cv::Mat a, b, la, lb;
  sim.render(cam, still, 5, a, &la);
  sim.render(cam, walk, 5, b, &lb);
  (void)a;
  EXPECT_GT(cv::norm(la, lb, cv::NORM_L1), 0);  // jitter moves the image
  // Blur lowers the horizontal gradient energy of Y at vertical edges (noise off).
  World pw = baseWorld();
  addPanel(pw, "yellow", 1.5, 0.2, 0.3, 0.2, 0.6);
  addPanel(pw, "blue", 1.5, -0.2, 0.3, 0.2, 0.6);
  const CameraSimulator clean(pw, ambientOnly(), cleanConfig());
  cv::Mat sharp, blurred, lbl;
  clean.render(eyeCamera(), still, 5, sharp, nullptr);
  clean.render(eyeCamera(), turn, 5, blurred, &lbl);
  auto gradEnergy = [](const cv::Mat& img) {
    std::vector<cv::Mat> ch;
    cv::split(img, ch);
    cv::Mat gx;
    cv::Sobel(ch[0], gx, CV_32F, 1, 0);
    return cv::norm(gx, cv::NORM_L2);
  };
  EXPECT_LT(gradEnergy(blurred), 0.7 * gradEnergy(sharp));
  // Blur integrates linear light, so the encoded mean rises a little (gamma is concave) but stays close.
  EXPECT_NEAR(cv::mean(blurred)[0], cv::mean(sharp)[0], 3.0);
  // Labels are not blurred: the same as the still frame.
  cv::Mat lstill;
  clean.render(eyeCamera(), still, 5, sharp, &lstill);
  EXPECT_EQ(cv::norm(lbl, lstill, cv::NORM_INF), 0);
}

TEST(SimReference, FastAgreesWithReferenceRenderer) {
  const World w = sim::makeSoccerWorld();
  const CameraSimulator sim(w, w.illuminations.front());
  int n = 0;
  for (int i = 0; i < 6; ++i) {
    const Pose2 p{-1.8 + 0.7 * i, -0.9 + 0.35 * i, 0.9 * i};
    const HeadAngles h{0.3 * std::sin(i), -0.35 + 0.12 * i};
    const Camera cam(CameraIntrinsics{}, CameraPose::fromRobot(p, h, HeadGeometry{}));
    CameraMotion mo;
    mo.walking = i % 2 == 1;
    mo.gaitPhase = 0.1 * i;
    mo.turn = 0.3 * i;
    cv::Mat a, la, b, lb;
    sim.render(cam, mo, 100 + i, a, &la);
    sim.renderReference(cam, mo, 100 + i, b, &lb);
    const double agree = 1.0 - cv::countNonZero(la != lb) / static_cast<double>(la.total());
    EXPECT_GE(agree, 0.99) << "pose " << i;
    // Colours agree too (grid-interpolated lighting vs exact per sub-sample).
    cv::Mat ai, bi, d;
    a.convertTo(ai, CV_32FC3);
    b.convertTo(bi, CV_32FC3);
    cv::absdiff(ai, bi, d);
    const cv::Scalar mad = cv::mean(d);
    EXPECT_LT(mad[0], 2.0) << "pose " << i;
    EXPECT_LT(mad[1], 1.5);
    EXPECT_LT(mad[2], 1.5);
    ++n;
  }
  EXPECT_EQ(n, 6);
}

TEST(SimReference, OtherSupersamplingAndImageSizes) {
  const World w = sim::makeSoccerWorld();
  CameraIntrinsics odd;
  odd.width = 150;  // not a multiple of 4 or 8: exercises the scalar tails
  odd.height = 101;
  for (int S : {1, 3}) {
    SimulatorConfig cfg;
    cfg.supersample = S;
    const CameraSimulator sim(w, w.illuminations.front(), cfg);
    for (const CameraIntrinsics& k : {CameraIntrinsics{}, odd}) {
      const Camera cam(k, CameraPose::fromRobot({-1.0, 0.4, 0.3}, {0.1, -0.25}, HeadGeometry{}));
      CameraMotion mo;
      mo.turn = 1.0;
      cv::Mat a, la, b, lb;
      sim.render(cam, mo, 9, a, &la);
      sim.renderReference(cam, mo, 9, b, &lb);
      ASSERT_EQ(a.size(), cv::Size(k.width, k.height));
      ASSERT_EQ(a.type(), CV_8UC3);
      ASSERT_EQ(la.type(), CV_8UC1);
      const double agree = 1.0 - cv::countNonZero(la != lb) / static_cast<double>(la.total());
      EXPECT_GE(agree, 0.99) << "S=" << S << " w=" << k.width;
      cv::Mat ai, bi, d;
      a.convertTo(ai, CV_32FC3);
      b.convertTo(bi, CV_32FC3);
      cv::absdiff(ai, bi, d);
      EXPECT_LT(cv::mean(d)[0], 2.0) << "S=" << S << " w=" << k.width;
    }
  }
}

// The exact bytes of render() are part of the contract: evaluation results and screenshot
// baselines depend on them, so a speed-up must not change a single output byte. These are
// FNV-1a hashes of image + labels recorded with the renderer before its vectorization; a
// mismatch means the float evaluation changed somewhere (order of operations, a different
// path for some pixels, ...). Update them only for an intended change of the model.
TEST(SimRegression, RenderBytesMatchRecordedHashes) {
  auto fnv = [](uint64_t h, const cv::Mat& m) {
    for (int y = 0; y < m.rows; ++y) {
      const uint8_t* p = m.ptr<uint8_t>(y);
      for (size_t i = 0; i < m.cols * m.elemSize(); ++i) h = (h ^ p[i]) * 0x100000001b3ull;
    }
    return h;
  };
  const World w = sim::makeSoccerWorld();
  CameraIntrinsics odd;
  odd.width = 150;
  odd.height = 101;
  struct Case {
    int supersample;
    bool oddSize, walking;
    double turn, pan;  // rad/s: blur (60 rad/s is longer than the row)
    uint64_t expected;
  };
  const Case cases[] = {
      {2, false, false, 0, 0, 0x4264184577810d2full},      {2, false, true, 0, 0, 0x2dc892b70fdd89beull},
      {2, false, true, 1.2, 1.0, 0xacb17fb20e5eb265ull},   {2, false, true, 0.005, 0, 0xf364cd31f9878972ull},
      {2, false, false, 60, 0, 0x4896972cecc45e6full},     {1, false, true, 0.6, 0, 0xd0012a3c8d33ba2eull},
      {3, false, false, -0.8, 0.3, 0xf294d5a29ccfc4dcull}, {4, true, true, 0.4, 0, 0x45d62611c77c34e1ull},
      {2, true, true, 0.9, -0.5, 0xdaadaf30b77e4d0cull},   {1, true, false, 0, 0, 0x8ea7352a7b5d061cull},
  };
  int i = 0;
  for (const Case& c : cases) {
    SimulatorConfig cfg;
    cfg.supersample = c.supersample;
    const CameraSimulator sim(w, w.illuminations.front(), cfg);
    const Pose2 p{-1.6 + 0.37 * i, -0.8 + 0.19 * i, 0.7 * i};
    const HeadAngles h{0.5 * std::sin(1.3 * i), -0.4 + 0.08 * i};
    const Camera cam(c.oddSize ? odd : CameraIntrinsics{}, CameraPose::fromRobot(p, h, HeadGeometry{}));
    CameraMotion mo;
    mo.walking = c.walking;
    mo.gaitPhase = 0.13 * i;
    mo.turn = c.turn;
    mo.headPanRate = c.pan;
    cv::Mat img, lab;
    sim.render(cam, mo, 1000 + i, img, &lab);
    const uint64_t got = fnv(fnv(0xcbf29ce484222325ull, img), lab);
    EXPECT_EQ(got, c.expected) << "case " << i << ": got 0x" << std::hex << got;
    ++i;
  }
}
