// VideoSource: image folders (sorted, YCbCr conversion, timestamps), video
// files written with cv::VideoWriter, pose tracks, fixed poses, bad inputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "chromaplan/color/ycbcr.hpp"
#include "chromaplan/stream/video_source.hpp"
#include "chromaplan/util/errors.hpp"

namespace fs = std::filesystem;
using namespace cp;

namespace {

std::string tempDir(const std::string& name) {
  fs::path p = fs::path(CHROMAPLAN_TEST_BINARY_DIR) / "tmp_video_tests" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

cv::Mat solid(int w, int h, uint8_t b, uint8_t g, uint8_t r) {
  return cv::Mat(h, w, CV_8UC3, cv::Scalar(b, g, r));
}

// Expected full-range BT.601 (JPEG) YCbCr of an RGB triple.
cv::Vec3d jpegYcbcr(double R, double G, double B) {
  return {0.299 * R + 0.587 * G + 0.114 * B, 128 - 0.168736 * R - 0.331264 * G + 0.5 * B,
          128 + 0.5 * R - 0.418688 * G - 0.081312 * B};
}

}  // namespace

TEST(StreamVideo, ImageFolderSortedAndConverted) {
  const std::string dir = tempDir("folder");
  // Written out of order, with mixed extensions and a non-image file.
  cv::imwrite(dir + "/img_002.png", solid(64, 48, 0, 0, 255));     // red
  cv::imwrite(dir + "/img_000.png", solid(64, 48, 255, 0, 0));     // blue
  cv::imwrite(dir + "/img_001.bmp", solid(64, 48, 0, 255, 0));     // green
  cv::imwrite(dir + "/img_003.PNG", solid(64, 48, 40, 120, 200));  // upper-case extension
  std::ofstream(dir + "/notes.txt") << "not an image";

  VideoSourceConfig cfg;
  cfg.input = dir;
  cfg.fps = 10;
  VideoSource src(cfg);
  EXPECT_EQ(src.kind(), VideoSource::Kind::Folder);
  EXPECT_EQ(src.imageFiles().size(), 4u);
  EXPECT_EQ(src.intrinsics().width, 64);
  EXPECT_EQ(src.intrinsics().height, 48);
  EXPECT_DOUBLE_EQ(src.intrinsics().fps, 10);
  EXPECT_NE(src.describe().find(dir), std::string::npos);

  const cv::Vec3d expected[4] = {jpegYcbcr(0, 0, 255), jpegYcbcr(0, 255, 0), jpegYcbcr(255, 0, 0),
                                 jpegYcbcr(200, 120, 40)};
  Frame f;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(src.next(f)) << i;
    EXPECT_EQ(f.index, static_cast<uint64_t>(i));
    EXPECT_NEAR(f.timestamp, i / 10.0, 1e-12);
    ASSERT_EQ(f.image.type(), CV_8UC3);
    const cv::Vec3b px = f.image.at<cv::Vec3b>(10, 10);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(px[c], expected[i][c], 1.0) << "frame " << i << " channel " << c;
    EXPECT_FALSE(f.cameraPose.has_value());
    EXPECT_TRUE(f.labels.empty());
  }
  EXPECT_FALSE(src.next(f));
}

TEST(StreamVideo, FixedPoseAndPoseTrack) {
  const std::string dir = tempDir("poses");
  for (int i = 0; i < 3; ++i) cv::imwrite(dir + "/f" + std::to_string(i) + ".png", solid(32, 24, 10, 20, 30 * i));
  {
    VideoSourceConfig cfg;
    cfg.input = dir;
    cfg.fixedCameraPose = CameraPose::fromEuler(Eigen::Vector3d(0.5, 0.2, 0.4), 0.3, -0.1, 0);
    VideoSource src(cfg);
    Frame f;
    ASSERT_TRUE(src.next(f));
    ASSERT_TRUE(f.cameraPose);
    EXPECT_NEAR(f.cameraPose->t.x(), 0.5, 1e-12);
  }
  const std::string csv = dir + "/track.csv";
  std::ofstream(csv) << "timestamp,x,y,theta_deg,pan_deg,tilt_deg\n"
                     << "# comment\n"
                     << "0.0,0,0,0,0,0\n"
                     << "0.0333,0.1,0,90,10,-5\n"
                     << "0.0667,0.1,0.2,90,20,-5\n";
  VideoSourceConfig cfg;
  cfg.input = dir;
  cfg.poseTrack = csv;
  cfg.fps = 30;
  VideoSource src(cfg);
  Frame f;
  ASSERT_TRUE(src.next(f));
  ASSERT_TRUE(src.next(f));
  ASSERT_TRUE(f.cameraPose);
  EXPECT_NEAR(f.odometryPose.x, 0.1, 1e-12);
  EXPECT_NEAR(f.odometryPose.theta, M_PI / 2, 1e-12);
  EXPECT_NEAR(f.head.pan, 10 * M_PI / 180, 1e-12);
  EXPECT_NEAR(f.odometry.dx, 0.1, 1e-12);
  ASSERT_TRUE(src.next(f));
  // Robot-frame increment: moved +0.2 in world y while facing +y -> forward.
  EXPECT_NEAR(f.odometry.dx, 0.2, 1e-9);
  EXPECT_NEAR(f.odometry.dy, 0.0, 1e-9);

  std::ofstream(dir + "/bad.csv") << "0,1,2\n";
  cfg.poseTrack = dir + "/bad.csv";
  try {
    VideoSource bad(cfg);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
  }
}

TEST(StreamVideo, VideoFile) {
  const std::string dir = tempDir("video");
  const std::string path = dir + "/clip.avi";
  {
    cv::VideoWriter vw(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15, cv::Size(80, 64));
    if (!vw.isOpened()) GTEST_SKIP() << "OpenCV cannot write MJPG/AVI on this system";
    for (int i = 0; i < 5; ++i) vw.write(solid(80, 64, 30, 60 + 30 * i, 200));
  }
  VideoSourceConfig cfg;
  cfg.input = path;
  VideoSource src(cfg);
  EXPECT_EQ(src.kind(), VideoSource::Kind::File);
  EXPECT_EQ(src.intrinsics().width, 80);
  EXPECT_EQ(src.intrinsics().height, 64);
  EXPECT_NEAR(src.intrinsics().fps, 15, 0.01);
  Frame f;
  int n = 0;
  double lastTs = -1;
  while (src.next(f)) {
    EXPECT_GT(f.timestamp, lastTs);
    lastTs = f.timestamp;
    const cv::Vec3d e = jpegYcbcr(200, 60 + 30 * n, 30);
    const cv::Vec3b px = f.image.at<cv::Vec3b>(32, 40);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(px[c], e[c], 6.0) << "frame " << n << " channel " << c;  // JPEG loss
    ++n;
  }
  EXPECT_EQ(n, 5);
  EXPECT_NEAR(lastTs, 4 / 15.0, 0.02);
}

TEST(StreamVideo, BadInputsNameThePath) {
  const std::string dir = tempDir("bad");
  auto expectError = [](const std::string& input, const std::string& needle) {
    VideoSourceConfig cfg;
    cfg.input = input;
    try {
      VideoSource src(cfg);
      FAIL() << input << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError(dir + "/missing.avi", dir + "/missing.avi");
  expectError(dir, dir);  // empty folder
  std::ofstream(dir + "/garbage.avi") << "this is not a video";
  expectError(dir + "/garbage.avi", dir + "/garbage.avi");
  fs::create_directories(dir + "/broken");
  std::ofstream(dir + "/broken/a.png") << "not a png";
  expectError(dir + "/broken", "a.png");
}
