// Writes the fuzz_run_log seed: a complete .cplog with every record kind and frame
// flag, but 4x3 images so the fuzzer's inputs stay small (a recorded simulator log
// holds about 100 KB per frame). Usage: fuzz_make_run_log_seed OUT.cplog
#include <cstdio>
#include <exception>

#include "chromaplan/stream/run_log.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.cplog\n", argv[0]);
    return 2;
  }
  try {
    cp::RunLogMetadata meta;
    meta.source = "fuzz seed";
    meta.world = "default";
    meta.intrinsics.width = 4;
    meta.intrinsics.height = 3;
    meta.extra = {{"seed", 1}, {"recovery", true}};
    cp::RunLogWriter w(argv[1], meta, {0});
    w.writeEvent(R"({"phase":"start","color":"green"})");
    for (int k = 0; k < 3; ++k) {
      cp::Frame f;
      f.index = static_cast<uint64_t>(k);
      f.timestamp = k / 30.0;
      f.image = cv::Mat(3, 4, CV_8UC3, cv::Scalar(16 * k, 128, 128));
      f.odometry = {0.01 * k, 0, 0.001};
      f.head = {0.1, -0.2};
      if (k >= 1) f.truePose = cp::Pose2{0.5, -0.25, 0.1 * k};
      if (k >= 2) {
        cp::CameraPose cam;
        cam.R.setIdentity();
        cam.t = {0.1, 0.2, 0.3};
        f.cameraPose = cam;
        f.labels = cv::Mat(3, 4, CV_8UC1, cv::Scalar(2));
      }
      w.writeFrame(f);
      w.writeEvent(R"({"frame":)" + std::to_string(k) + R"(,"state":"search"})");
    }
    w.close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_make_run_log_seed: %s\n", e.what());
    return 1;
  }
  return 0;
}
