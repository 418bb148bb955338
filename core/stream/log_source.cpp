#include "chromaplan/stream/log_source.hpp"

namespace cp {

LogSource::LogSource(const std::string& path) : path_(path), reader_(std::make_unique<RunLogReader>(path)) {}

bool LogSource::next(Frame& out) {
  events_.clear();
  return reader_->nextFrame(out, &events_);
}

std::string LogSource::describe() const {
  const std::string& src = reader_->metadata().source;
  return "log " + path_ + (src.empty() ? "" : " (recorded from: " + src + ")");
}

}  // namespace cp
