#include "chromaplan/views/run_player.hpp"

#include <algorithm>

namespace cp::views {

void RunPlayer::notify() const {
  if (listener_) listener_();
}

bool RunPlayer::startLive(const World& world, const LiveRunRequest& req) {
  if (job_.running()) return false;
  request_ = req;
  playing_ = false;
  return job_.startLive(world, req);
}

bool RunPlayer::startReplay(const World& world, const std::string& logPath) {
  if (job_.running()) return false;
  playing_ = false;
  return job_.startReplay(world, logPath);
}

RunPlayer::JobOutcome RunPlayer::poll(std::string* error) {
  if (!job_.finished()) return JobOutcome::None;
  const std::string err = job_.error();
  auto run = job_.take();
  if (!run) {
    if (error) *error = err;
    return JobOutcome::NoRun;
  }
  setTimeline(std::move(run));
  return JobOutcome::Run;
}

void RunPlayer::reset() {
  job_.cancel();
  job_.wait();
  job_.take();
  timeline_.reset();
  frame_ = 0;
  playing_ = false;
  state_ = RunState();
  notify();
}

void RunPlayer::setTimeline(std::unique_ptr<RunTimeline> t) {
  timeline_ = std::move(t);
  frame_ = -1;
  setFrame(0);
}

void RunPlayer::setFrame(int f) {
  if (!timeline_) return;
  f = std::clamp(f, 0, std::max(timeline_->frameCount() - 1, 0));
  if (f == frame_) return;
  frame_ = f;
  state_ = timeline_->state(f);
  notify();
}

void RunPlayer::stepPhase() {
  if (!timeline_) return;
  const int f = timeline_->nextPhaseFrame(frame_);
  setFrame(f >= 0 ? f : timeline_->frameCount() - 1);
}

void RunPlayer::stepColor() {
  if (!timeline_) return;
  const int f = timeline_->nextColorFrame(frame_);
  setFrame(f >= 0 ? f : timeline_->frameCount() - 1);
}

void RunPlayer::updateState(const std::function<void(RunState&)>& f) {
  f(state_);
  notify();
}

void RunPlayer::advance(double dt) {
  if (!playing_ || !timeline_) return;
  playAccum_ += dt * timeline_->fps() * speed_;
  const int steps = static_cast<int>(playAccum_);
  playAccum_ -= steps;
  if (steps > 0) {
    const int last = timeline_->frameCount() - 1;
    if (frame_ >= last) {
      playing_ = false;
      return;
    }
    setFrame(std::min(frame_ + steps, last));
  }
}

void RunPlayer::setSpeed(double s) {
  speed_ = std::clamp(s, kMinSpeed, kMaxSpeed);
}

}  // namespace cp::views
