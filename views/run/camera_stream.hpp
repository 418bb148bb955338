// A live/video/image-folder stream for the Camera panel (`chromaplan-gui --camera`):
// a worker thread pulls frames from cp::VideoSource at the stream's own pace and
// segments them with a loaded color map (if any); the GUI takes the latest one.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "chromaplan/color/map_bundle.hpp"
#include "chromaplan/views/run_timeline.hpp"
#include "chromaplan/views/view_data.hpp"

namespace cp::views {

class CameraStream {
 public:
  // Opens the input (device number, video file or image folder). Throws InputError.
  CameraStream(const std::string& input, std::shared_ptr<const color::MapBundle> map, bool loop = true);
  ~CameraStream();
  // The newest frame if one arrived since the last call.
  std::optional<CameraFrameView> takeFrame();
  std::string describe() const { return describe_; }
  std::string error() const;
  uint64_t framesRead() const { return frames_.load(); }
  std::shared_ptr<const color::MapBundle> map() const { return map_; }

 private:
  void loop();
  std::string input_, describe_;
  std::shared_ptr<const color::MapBundle> map_;
  bool loop_ = true;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> frames_{0};
  mutable std::mutex mu_;
  std::optional<CameraFrameView> latest_;
  std::string error_;
  std::thread thread_;
};

// The state the GUI shows for a stream frame: the frame itself, color-space samples
// labelled by its segmentation (label k = the map's color k-1) and the map's
// Gaussians (none without a map). The run fields of `state` are left as they are.
void showStreamFrame(RunState& state, CameraFrameView frame, const color::MapBundle* map);

}  // namespace cp::views
