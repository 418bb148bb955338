#include "chromaplan/views/run/camera_stream.hpp"

#include <chrono>

#include "chromaplan/color/segment.hpp"
#include "chromaplan/stream/video_source.hpp"
#include "chromaplan/views/run/state_views.hpp"

namespace cp::views {

namespace {
std::unique_ptr<VideoSource> open(const std::string& input) {
  VideoSourceConfig cfg;
  cfg.input = input;
  return std::make_unique<VideoSource>(cfg);
}
}  // namespace

CameraStream::CameraStream(const std::string& input, std::shared_ptr<const color::MapBundle> map, bool loop)
    : input_(input), map_(std::move(map)), loop_(loop) {
  auto src = open(input_);  // throws InputError naming the input
  describe_ = src->describe();
  thread_ = std::thread([this] { this->loop(); });
}

CameraStream::~CameraStream() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void CameraStream::loop() {
  try {
    auto src = open(input_);
    Frame f;
    auto last = std::chrono::steady_clock::now();
    double lastTs = -1;
    while (!stop_) {
      if (!src->next(f)) {
        if (!loop_ || src->kind() == VideoSource::Kind::Device) break;
        src = open(input_);  // video files and folders loop
        lastTs = -1;
        continue;
      }
      // Files and folders: keep the recorded pace (devices deliver in real time).
      if (src->kind() != VideoSource::Kind::Device && lastTs >= 0) {
        const double dt = std::clamp(f.timestamp - lastTs, 0.0, 0.5);
        std::this_thread::sleep_until(last + std::chrono::duration<double>(dt));
      }
      last = std::chrono::steady_clock::now();
      lastTs = f.timestamp;
      CameraFrameView v;
      v.ycbcr = f.image;
      if (map_) color::segment(map_->map, f.image, v.segmentation);
      v.labelPalette.push_back({0, 0, 0});
      if (map_)
        for (const auto& c : map_->set.colors()) v.labelPalette.push_back({c.display.r, c.display.g, c.display.b});
      v.imageFrame = static_cast<int>(f.index);
      char buf[96];
      std::snprintf(buf, sizeof buf, "stream frame %llu (t %.2f s)%s", static_cast<unsigned long long>(f.index),
                    f.timestamp, map_ ? "" : ", no color map loaded");
      v.caption = buf;
      ++frames_;
      std::lock_guard<std::mutex> l(mu_);
      latest_ = std::move(v);
    }
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> l(mu_);
    error_ = e.what();
  }
}

std::optional<CameraFrameView> CameraStream::takeFrame() {
  std::lock_guard<std::mutex> l(mu_);
  std::optional<CameraFrameView> v = std::move(latest_);
  latest_.reset();
  return v;
}

void showStreamFrame(RunState& state, CameraFrameView frame, const color::MapBundle* map) {
  state.camera = std::move(frame);
  state.samples =
      colorSamples(state.camera.ycbcr, state.camera.segmentation, 4, [](int l) { return l > 0 ? l - 1 : -1; });
  state.gaussians.clear();
  if (map)
    for (size_t i = 0; i < map->set.size(); ++i)
      state.gaussians.push_back(gaussianDisplay(map->set, static_cast<color::Label>(i + 1)));
}

std::string CameraStream::error() const {
  std::lock_guard<std::mutex> l(mu_);
  return error_;
}

}  // namespace cp::views
