// EditHistory: whole-World snapshots, labels, redo cleared by a new edit, the depth limit.
#include <gtest/gtest.h>

#include "chromaplan/views/document/edit_history.hpp"

namespace cp::views {
namespace {

World named(const std::string& n) {
  World w;
  w.name = n;
  return w;
}

TEST(EditHistory, UndoRedoSwapSnapshotsAndKeepLabels) {
  EditHistory h;
  World cur = named("a");
  EXPECT_FALSE(h.canUndo());
  EXPECT_FALSE(h.undo(cur));
  h.push(cur, "rename b");
  cur = named("b");
  h.push(cur, "rename c");
  cur = named("c");
  EXPECT_EQ(h.undoLabel(), "rename c");
  EXPECT_EQ(h.redoLabel(), "");
  ASSERT_TRUE(h.undo(cur));
  EXPECT_EQ(cur.name, "b");
  EXPECT_EQ(h.redoLabel(), "rename c");
  ASSERT_TRUE(h.undo(cur));
  EXPECT_EQ(cur.name, "a");
  EXPECT_FALSE(h.undo(cur));
  ASSERT_TRUE(h.redo(cur));
  EXPECT_EQ(cur.name, "b");
  ASSERT_TRUE(h.redo(cur));
  EXPECT_EQ(cur.name, "c");
  EXPECT_FALSE(h.redo(cur));
}

TEST(EditHistory, NewEditClearsRedo) {
  EditHistory h;
  World cur = named("a");
  h.push(cur, "to b");
  cur = named("b");
  ASSERT_TRUE(h.undo(cur));
  EXPECT_TRUE(h.canRedo());
  h.push(cur, "to x");
  cur = named("x");
  EXPECT_FALSE(h.canRedo());
  ASSERT_TRUE(h.undo(cur));
  EXPECT_EQ(cur.name, "a");
}

TEST(EditHistory, DropsTheOldestBeyondTheLimit) {
  EditHistory h(3);
  World cur = named("0");
  for (int i = 1; i <= 5; ++i) {
    h.push(cur, "step " + std::to_string(i));
    cur = named(std::to_string(i));
  }
  EXPECT_EQ(h.undoDepth(), 3u);
  while (h.undo(cur)) {
  }
  EXPECT_EQ(cur.name, "2");  // steps 1 and 2 fell off
  h.clear();
  EXPECT_FALSE(h.canUndo());
  EXPECT_FALSE(h.canRedo());
}

TEST(EditHistory, RevisionsNameTheStates) {
  EditHistory h;
  World cur = named("a");
  const uint64_t a = h.revision();
  h.push(cur, "to b");
  cur = named("b");
  const uint64_t b = h.revision();
  EXPECT_NE(a, b);
  ASSERT_TRUE(h.undo(cur));
  EXPECT_EQ(h.revision(), a);
  ASSERT_TRUE(h.redo(cur));
  EXPECT_EQ(h.revision(), b);
  ASSERT_TRUE(h.undo(cur));
  h.push(cur, "to c");  // a new branch: a state never seen before
  EXPECT_NE(h.revision(), a);
  EXPECT_NE(h.revision(), b);
  const uint64_t c = h.revision();
  h.clear();
  EXPECT_NE(h.revision(), a);
  EXPECT_NE(h.revision(), b);
  EXPECT_NE(h.revision(), c);
}

}  // namespace
}  // namespace cp::views
