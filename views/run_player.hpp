// Plays a run: the timeline (a RecordedRun or a test double), the worker job that
// produces the next one, the current frame and its RunState, and the play state.
// No GL: the Workbench listens for state changes and refreshes its views.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "chromaplan/views/run/run_job.hpp"
#include "chromaplan/views/run_timeline.hpp"

namespace cp::views {

class RunPlayer {
 public:
  // Called whenever state() changes (frame, timeline, reset, updateState).
  void setListener(std::function<void()> l) { listener_ = std::move(l); }

  // ---- the worker job (learning run or log replay); false if one is running
  bool startLive(const World& world, const LiveRunRequest& req);
  bool startReplay(const World& world, const std::string& logPath);
  const RunJob& job() const { return job_; }
  RunJob& job() { return job_; }
  // The request the Run dialog edits and the next automatic run uses.
  LiveRunRequest& request() { return request_; }
  const LiveRunRequest& request() const { return request_; }
  // After a job has finished: Run if its run is now the timeline, NoRun if it gave
  // none (*error: the job's error, empty if it was cancelled). None while running or idle.
  enum class JobOutcome { None, Run, NoRun };
  JobOutcome poll(std::string* error = nullptr);
  // Cancels and joins any job, drops the timeline, back to frame 0 and an empty state.
  void reset();

  // ---- the timeline and the frame
  void setTimeline(std::unique_ptr<RunTimeline> t);  // shows frame 0
  const RunTimeline* timeline() const { return timeline_.get(); }
  int frame() const { return frame_; }
  void setFrame(int f);  // clamped; no-op without a timeline
  void stepPhase();      // to the next phase change, else the last frame
  void stepColor();      // to the next color change, else the last frame
  const RunState& state() const { return state_; }
  // Replaces parts of the state outside the timeline (a live camera stream).
  void updateState(const std::function<void(RunState&)>& f);

  // ---- playing at the timeline's fps times speed()
  bool playing() const { return playing_; }
  void setPlaying(bool p) { playing_ = p; }
  void togglePlaying() { playing_ = !playing_; }
  void advance(double dtSeconds);  // moves the frame while playing; stops at the end
  // Playback speed, a factor of real time in [kMinSpeed, kMaxSpeed] (clamped).
  static constexpr double kMinSpeed = 0.25, kMaxSpeed = 4.0;
  double speed() const { return speed_; }
  void setSpeed(double s);
  void slower() { setSpeed(speed_ / 2); }  // halves, down to kMinSpeed
  void faster() { setSpeed(speed_ * 2); }  // doubles, up to kMaxSpeed

 private:
  void notify() const;

  std::unique_ptr<RunTimeline> timeline_;
  int frame_ = 0;
  bool playing_ = false;
  double playAccum_ = 0;
  double speed_ = 1.0;
  RunState state_;
  RunJob job_;
  LiveRunRequest request_;
  std::function<void()> listener_;
};

}  // namespace cp::views
