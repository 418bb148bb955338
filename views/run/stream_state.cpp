#include "chromaplan/views/run/stream_state.hpp"

#include "chromaplan/color/map_bundle.hpp"

namespace cp::views {

void applyStreamFrame(CameraFrameView frame, const color::MapBundle* map, RunState& state) {
  state.camera = std::move(frame);
  state.samples.clear();
  const cv::Mat& im = state.camera.ycbcr;
  for (int y = 2; y < im.rows; y += 4)
    for (int x = 2; x < im.cols; x += 4) {
      const cv::Vec3b p = im.at<cv::Vec3b>(y, x);
      const int l = state.camera.segmentation.empty() ? 0 : state.camera.segmentation.at<uint8_t>(y, x);
      state.samples.push_back({{p[0], p[1], p[2]}, l > 0 ? l - 1 : -1});
    }
  state.gaussians.clear();
  if (!map) return;
  for (size_t i = 0; i < map->set.size(); ++i) {
    const auto label = static_cast<color::Label>(i + 1);
    const auto& m = map->set.at(label);
    GaussianDisplay g;
    g.name = m.name;
    g.rgb = {m.display.r, m.display.g, m.display.b};
    g.samples = static_cast<int>(m.stats.count());
    g.valid = m.valid;
    for (int c = 0; c < 3; ++c) {
      g.mean[c] = m.stats.mean(c);
      g.var[c] = map->set.variance(label, c);
    }
    state.gaussians.push_back(g);
  }
}

}  // namespace cp::views
