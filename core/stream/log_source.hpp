// Replays a run log as a FrameSource. Frames come back bit-identical to what was
// recorded; event records between frames are collected and available through
// eventsBeforeLastFrame(). A corrupt or truncated log throws InputError at the
// bad record after every intact frame before it has been delivered.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "chromaplan/stream/frame.hpp"
#include "chromaplan/stream/run_log.hpp"

namespace cp {

class LogSource : public FrameSource {
 public:
  explicit LogSource(const std::string& path);  // throws InputError on a bad header

  bool next(Frame& out) override;
  CameraIntrinsics intrinsics() const override { return reader_->metadata().intrinsics; }
  std::string describe() const override;

  const RunLogReader& reader() const { return *reader_; }
  const RunLogMetadata& metadata() const { return reader_->metadata(); }
  // Event records (JSON text) read since the previous frame, up to the frame last returned
  // (or up to the end record once next() returned false).
  const std::vector<std::string>& eventsBeforeLastFrame() const { return events_; }

 private:
  std::string path_;
  std::unique_ptr<RunLogReader> reader_;
  std::vector<std::string> events_;
};

}  // namespace cp
