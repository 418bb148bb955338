// Test hook for chromaplan-gui: a line-based script run between frames.
//   load PATH | move OBJECT_ID DX DY | expect-violation [OBJECT_ID] | expect-no-violation
//   save PATH | screenshot PATH | frames N | play | pause | undo | redo | top-down on|off | quit
//   run-learning [SEED] | replay LOG   (start on the worker thread; frames pass until it ends)
//   expect-run [COLOR] | expect-no-run | frame N|end | next-phase | next-color | export DIR
//   expect-frame N|end | speed S (playback, clamped to 0.25..4) | expect-speed S
//   expect-field-ground X Y (Field 3D: the pixel showing field point X,Y reads back as X,Y, 1 cm)
//   open PATH (File > Open world...) | expect-world NAME
//   key [ctrl+][shift+][alt+]KEY   (a letter, digit, [, ], space, left, right, home, end, escape,
//                                   enter or tab: pressed for one frame, then released)
//   click X Y (left button, window coordinates) | expect-popup on|off (a menu, popup or modal open)
//   press BUTTON        (a button of the open modal, on the next frame, as if clicked)
//   expect-modal TITLE... | expect-no-modal | expect-status TEXT... (a part of the status line)
//   expect-playing on|off | expect-dirty on|off | expect-stale on|off
//   expect-window-within W H (framebuffer pixels) | ui-scale S (View > UI scale) | expect-ui-scale S
//   open-image PATH (File > Open image...) | select X Y W H (image pixels, as a click or drag)
//   correct COLOR|remove (the selection: add to COLOR, or remove from the map; one undo step)
//   expect-label X Y COLOR|none | expect-label-not X Y COLOR|none (the pixel in the shown map)
//   expect-corrections N | expect-table-colors A,B,... | expect-table-count COLOR N|- (the Colors table)
//   expect-window-shown (the window system shows the last frame drawn, pixel for pixel:
//                        every redrawn rectangle was presented) | skip-present (the next
//                        frame drawn is not presented: the check's negative twin)
//   export-current-frame on|off | expect-export-current-frame on|off (Export's "current frame")
//   expect-ui-font FILE|bitmap (the TTF's file name, or ImGui's bitmap font) | expect-window-icon
//   expect-data-dir DIR (where assets/ and worlds/ were found: views/asset_paths.hpp)
//   colorspace-view 3d|cbcr|ycb|ycr | colorspace-full-cube on|off | colorspace-sigma 1|2|3 on|off
//   expect-colorspace-box full|fitted (the Color space panel's radio buttons, buttons and toggles)
//   mark-renders | expect-renders none|some|N (VTK view renders since mark-renders, all views)
//   render-every-frame on|off (the behaviour before rendering on demand)
//   signal FILE ACTION... | signal-menu FILE MENU[/ITEM] (for a driver outside the app, e.g.
//     xdotool: FILE gets "N ACTION..." or "N click X Y" at the centre of that menu item as last
//     drawn, N counting up; written atomically)
//   wait-modal SECONDS TITLE... | wait-popup SECONDS (frames pass until the modal / a menu or
//     popup is open; fails after SECONDS) | wait-seconds SECONDS (frames pass meanwhile)
//   fail TEXT...
// Blank lines and lines starting with '#' are ignored. Any failure ends the app with exit code 1.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace cp::views {
class ImGuiSession;
class RenderContext;
class Workbench;
}  // namespace cp::views

namespace cp::gui {

class Script {
 public:
  // Throws std::runtime_error if the file cannot be read.
  explicit Script(const std::string& path);
  // The window and the ImGui session (keys, sizes, UI scale); without them those commands fail.
  void attach(views::RenderContext& ctx, const views::ImGuiSession& session) {
    ctx_ = &ctx;
    session_ = &session;
  }
  // Runs commands until one needs frames to pass. Returns false when finished.
  // `screenshotPath` is set when the caller must capture the frame just rendered.
  bool step(views::Workbench& wb, std::string& screenshotPath);
  bool failed() const { return failed_; }
  bool quit() const { return quit_; }
  // skip-present: the next frame drawn is not presented (the window keeps the one before).
  bool takeSkipPresent() { return std::exchange(skipPresent_, false); }
  const std::string& error() const { return error_; }

 private:
  struct Line {
    int number;
    std::vector<std::string> words;
  };
  views::RenderContext* ctx_ = nullptr;
  const views::ImGuiSession* session_ = nullptr;
  std::vector<int> held_;  // keys pressed by `key`, released before the next command
  std::vector<Line> lines_;
  std::string path_;
  size_t pc_ = 0;
  long rendersAtMark_ = 0;
  int wait_ = 0;
  bool waitRun_ = false;
  // wait-modal / wait-popup / wait-seconds: what is waited for and until when (steady clock, s).
  enum class WaitFor { None, Modal, Popup, Time } waitFor_ = WaitFor::None;
  std::string waitTitle_;
  double waitUntil_ = 0;
  int signals_ = 0;
  bool failed_ = false, quit_ = false, skipPresent_ = false;
  std::string error_;
};

}  // namespace cp::gui
