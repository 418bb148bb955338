// WorldDocument without any GL: dirty flag, constraint violations, undo/redo,
// continuous edits, selection, listener notifications, load/save.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/views/document/world_document.hpp"
#include "chromaplan/world/world_io.hpp"

namespace cp::views {
namespace {

namespace fs = std::filesystem;

const std::string kDefault = std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(CHROMAPLAN_TEST_BINARY_DIR) / "world_document" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

struct Recorder {
  std::vector<DocumentChange> changes;
  WorldDocument::Listener listener() {
    return [this](DocumentChange c) { changes.push_back(c); };
  }
  int count(DocumentChange c) const { return static_cast<int>(std::count(changes.begin(), changes.end(), c)); }
};

TEST(WorldDocument, LoadIsCleanAndChecked) {
  WorldDocument doc;
  Recorder rec;
  doc.setListener(rec.listener());
  doc.load(kDefault);
  EXPECT_EQ(doc.path(), kDefault);
  EXPECT_FALSE(doc.dirty());
  EXPECT_TRUE(doc.violations().empty());
  EXPECT_FALSE(doc.history().canUndo());
  EXPECT_EQ(doc.selected(), -1);
  EXPECT_EQ(doc.selectedColor(), -1);
  EXPECT_EQ(rec.count(DocumentChange::World), 1);
  EXPECT_GE(doc.objectIndex("beacon_blue_pink"), 0);
  EXPECT_EQ(doc.objectIndex("no_such_object"), -1);
  EXPECT_GE(doc.colorIndex("pink"), 0);
  EXPECT_EQ(doc.colorIndex("no_such_color"), -1);
}

TEST(WorldDocument, MoveIntoViolationThenUndoRedo) {
  WorldDocument doc;
  doc.load(kDefault);
  const World original = doc.world();
  const int moved = doc.objectIndex("beacon_blue_pink"), other = doc.objectIndex("beacon_pink_blue");
  // The GUI test's move: next to beacon_pink_blue, breaking the 600 mm rule.
  ASSERT_TRUE(doc.moveObject("beacon_blue_pink", 0, 2.9));
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.selected(), moved);
  EXPECT_EQ(doc.history().undoLabel(), "move beacon_blue_pink");
  const auto bad = doc.violatingObjects();
  EXPECT_NE(std::find(bad.begin(), bad.end(), moved), bad.end());
  EXPECT_NE(std::find(bad.begin(), bad.end(), other), bad.end());
  EXPECT_TRUE(std::is_sorted(bad.begin(), bad.end()));
  EXPECT_EQ(std::adjacent_find(bad.begin(), bad.end()), bad.end());

  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.violations().empty());
  EXPECT_DOUBLE_EQ(doc.world().objects[moved].pose.y, original.objects[moved].pose.y);
  EXPECT_FALSE(doc.dirty());  // back at the loaded state (the mark follows the undo history)
  ASSERT_TRUE(doc.redo());
  EXPECT_FALSE(doc.violations().empty());
  EXPECT_DOUBLE_EQ(doc.world().objects[moved].pose.y, original.objects[moved].pose.y + 2.9);
  EXPECT_FALSE(doc.moveObject("no_such_object", 1, 1));
}

TEST(WorldDocument, ContinuousEditIsOneUndoStep) {
  WorldDocument doc;
  doc.load(kDefault);
  const double y0 = doc.world().objects[0].pose.y;
  doc.beginContinuousEdit();
  for (int i = 0; i < 5; ++i) {
    doc.mutableWorld().objects[0].pose.y += 0.01;
    doc.worldChanged();
  }
  doc.endContinuousEdit("drag", true);
  EXPECT_EQ(doc.history().undoDepth(), 1u);
  EXPECT_EQ(doc.history().undoLabel(), "drag");
  ASSERT_TRUE(doc.undo());
  EXPECT_DOUBLE_EQ(doc.world().objects[0].pose.y, y0);

  // A click without change records nothing, and an end without a begin neither.
  doc.beginContinuousEdit();
  doc.endContinuousEdit("click", false);
  doc.endContinuousEdit("stray", true);
  EXPECT_EQ(doc.history().undoDepth(), 0u);
}

TEST(WorldDocument, SelectionFollowsTheWorld) {
  WorldDocument doc;
  Recorder rec;
  doc.setListener(rec.listener());
  doc.load(kDefault);
  const int last = static_cast<int>(doc.world().objects.size()) - 1;
  doc.select(last);
  doc.edit("remove last", [](World& w) { w.objects.pop_back(); });
  EXPECT_EQ(doc.selected(), -1);  // the selected object is gone

  const int pink = doc.colorIndex("pink");
  doc.selectColor(pink);
  doc.selectColor(pink);  // no change, no notification
  EXPECT_EQ(doc.selectedColor(), pink);
  EXPECT_EQ(rec.count(DocumentChange::ColorSelection), 1);
  doc.selectColor(1000);
  EXPECT_EQ(doc.selectedColor(), -1);
  EXPECT_EQ(rec.count(DocumentChange::ColorSelection), 2);

  doc.selectColor(pink);
  doc.set(doc.world(), "");
  EXPECT_EQ(doc.selectedColor(), -1);
  EXPECT_FALSE(doc.dirty());
}

TEST(WorldDocument, SaveClearsDirtyAndRoundTrips) {
  const fs::path dir = scratch("save");
  WorldDocument doc;
  doc.load(kDefault);
  ASSERT_TRUE(doc.moveObject("beacon_pink_yellow", 0.25, 0));
  const std::string out = (dir / "moved.json").string();
  doc.save(out);
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(doc.path(), out);
  const World back = loadWorld(out);
  const int i = doc.objectIndex("beacon_pink_yellow");
  EXPECT_DOUBLE_EQ(back.objects[i].pose.x, doc.world().objects[i].pose.x);
  EXPECT_TRUE(doc.history().canUndo());  // saving keeps the history
}

TEST(WorldDocument, BadFilesLeaveTheDocumentUnchanged) {
  const fs::path dir = scratch("bad");
  WorldDocument doc;
  doc.load(kDefault);
  ASSERT_TRUE(doc.moveObject("beacon_pink_yellow", 0.25, 0));
  const std::string bad = (dir / "broken.json").string();
  std::ofstream(bad) << "{ \"format\": ";
  EXPECT_THROW(doc.load(bad), InputError);
  EXPECT_EQ(doc.path(), kDefault);
  EXPECT_TRUE(doc.dirty());
  EXPECT_TRUE(doc.history().canUndo());
  EXPECT_ANY_THROW(doc.save((dir / "no_dir" / "x.json").string()));
  EXPECT_EQ(doc.path(), kDefault);
  EXPECT_TRUE(doc.dirty());
}

TEST(WorldDocument, DirtyFollowsTheUndoHistory) {
  const fs::path dir = scratch("dirty");
  WorldDocument doc;
  doc.load(kDefault);
  ASSERT_TRUE(doc.moveObject("beacon_pink_yellow", 0.25, 0));
  ASSERT_TRUE(doc.moveObject("beacon_pink_yellow", 0.25, 0));
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.dirty());  // one move from the loaded state
  ASSERT_TRUE(doc.undo());
  EXPECT_FALSE(doc.dirty());
  ASSERT_TRUE(doc.redo());
  EXPECT_TRUE(doc.dirty());
  // Saved after the first move: that state is clean, the loaded one dirty now.
  doc.save((dir / "one_move.json").string());
  EXPECT_FALSE(doc.dirty());
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.dirty());
  ASSERT_TRUE(doc.redo());
  EXPECT_FALSE(doc.dirty());
  // A new edit after undo drops the redo branch: the saved state cannot come back.
  ASSERT_TRUE(doc.undo());
  ASSERT_TRUE(doc.moveObject("beacon_pink_yellow", 0, 0.1));
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.dirty());
}

TEST(WorldDocument, GestureIsDirtyUntilUndone) {
  WorldDocument doc;
  doc.load(kDefault);
  doc.beginContinuousEdit();
  doc.mutableWorld().objects[0].pose.y += 0.01;
  doc.worldChanged();
  EXPECT_TRUE(doc.dirty());  // mid-drag, before any undo step exists
  doc.endContinuousEdit("drag", true);
  EXPECT_TRUE(doc.dirty());
  ASSERT_TRUE(doc.undo());
  EXPECT_FALSE(doc.dirty());
}

TEST(WorldDocument, ChangedSinceARevision) {
  WorldDocument doc;
  doc.load(kDefault);
  const uint64_t ran = doc.revision();  // e.g. the state a run was started from
  EXPECT_FALSE(doc.changedSince(ran));
  ASSERT_TRUE(doc.moveObject("beacon_pink_yellow", 0.25, 0));
  EXPECT_TRUE(doc.changedSince(ran));
  ASSERT_TRUE(doc.undo());
  EXPECT_FALSE(doc.changedSince(ran));
  doc.mutableWorld().objects[0].pose.x += 0.01;
  doc.worldChanged();
  EXPECT_TRUE(doc.changedSince(ran));
  doc.load(kDefault);  // the same file again is a new world: no old revision matches it
  EXPECT_TRUE(doc.changedSince(ran));
}

TEST(WorldDocument, MissingFileIsFileNotFoundAndKeepsTheWorld) {
  const fs::path dir = scratch("missing");
  WorldDocument doc;
  doc.load(kDefault);
  const std::string name = doc.world().name;
  const std::string missing = (dir / "no_such_world.json").string();
  try {
    doc.load(missing);
    FAIL() << "loading a missing file did not throw";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "file not found: " + missing);
  }
  // A dangling link is a missing file too.
  const fs::path link = dir / "dangling.json";
  fs::create_symlink(dir / "gone.json", link);
  EXPECT_THROW(doc.load(link.string()), InputError);
  EXPECT_EQ(doc.path(), kDefault);
  EXPECT_EQ(doc.world().name, name);
  EXPECT_FALSE(doc.dirty());
  // A directory exists: its error is loadWorld's, naming the path.
  try {
    doc.load(dir.string());
    FAIL() << "loading a directory did not throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("file not found"), std::string::npos) << e.what();
  }
  EXPECT_EQ(doc.path(), kDefault);
}

// Map corrections (issue 11) share the undo history with world edits: one Ctrl+Z
// undoes whichever came last, and they never make the world dirty.
TEST(WorldDocument, MapCorrectionsAreUndoneInOrderWithWorldEdits) {
  WorldDocument doc;
  Recorder rec;
  doc.load(kDefault);
  doc.setListener(rec.listener());
  const std::string id = doc.world().objects.at(0).id;
  EXPECT_FALSE(doc.addCorrection({1, {}}, "nothing"));  // no cells: no step
  EXPECT_FALSE(doc.canUndo());
  ASSERT_TRUE(doc.addCorrection({2, {9, 3, 3}}, "add 2 cells to white"));
  EXPECT_EQ(doc.mapEditor().corrections().at(0).cells, (std::vector<uint32_t>{3, 9}));
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(rec.count(DocumentChange::MapCorrections), 1);
  ASSERT_TRUE(doc.moveObject(id, 0.1, 0));
  ASSERT_TRUE(doc.addCorrection({0, {4}}, "remove 1 cells from the map"));
  EXPECT_EQ(doc.undoLabel(), "remove 1 cells from the map");
  const auto revision = doc.mapEditor().revision();

  ASSERT_TRUE(doc.undo());  // the removal
  EXPECT_EQ(doc.mapEditor().corrections().size(), 1u);
  EXPECT_NE(doc.mapEditor().revision(), revision);
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.undoLabel(), "move " + id);
  EXPECT_EQ(doc.redoLabel(), "remove 1 cells from the map");
  ASSERT_TRUE(doc.undo());  // the move
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(doc.mapEditor().corrections().size(), 1u);
  ASSERT_TRUE(doc.undo());  // the first correction
  EXPECT_TRUE(doc.mapEditor().corrections().empty());
  EXPECT_FALSE(doc.undo());

  ASSERT_TRUE(doc.redo());
  ASSERT_TRUE(doc.redo());
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.mapEditor().corrections().size(), 1u);
  // A new edit drops what could be redone (the removal).
  ASSERT_TRUE(doc.addCorrection({1, {7}}, "add 1 cells to green"));
  EXPECT_FALSE(doc.canRedo());
  EXPECT_FALSE(doc.redo());
  EXPECT_EQ(doc.mapEditor().corrections().back().label, 1);
  EXPECT_EQ(rec.count(DocumentChange::MapCorrections), 6);
  // A new world forgets them.
  doc.load(kDefault);
  EXPECT_TRUE(doc.mapEditor().corrections().empty());
  EXPECT_FALSE(doc.canUndo());
}

}  // namespace
}  // namespace cp::views
