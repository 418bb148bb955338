// The file dialog's GUI-free part (views/document/file_listing): filtering by extension,
// order, hidden files, parent directories, typed paths and errors returned, not thrown.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "chromaplan/views/document/file_listing.hpp"

namespace cp::views {
namespace {

namespace fs = std::filesystem;

class FileListing : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(CHROMAPLAN_TEST_BINARY_DIR) / "file_listing" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "worlds");
    fs::create_directories(dir_ / "Art");
    fs::create_directories(dir_ / ".cache");
    for (const char* f : {"b.json", "A.JSON", "run.cplog", "map.cpmap", "notes.txt", ".hidden.json", "x.tar.gz"})
      std::ofstream(dir_ / f) << "12345";
  }
  std::vector<std::string> names(const DirectoryListing& l) const {
    std::vector<std::string> n;
    for (const auto& e : l.entries) n.push_back(e.name);
    return n;
  }
  fs::path dir_;
};

TEST_F(FileListing, DirectoriesFirstThenFilesMatchingTheFilterByName) {
  const DirectoryListing l = listDirectory(dir_.string(), {".json"});
  EXPECT_TRUE(l.error.empty()) << l.error;
  EXPECT_EQ(names(l), (std::vector<std::string>{"Art", "worlds", "A.JSON", "b.json"}));
  EXPECT_TRUE(l.entries[0].directory);
  EXPECT_FALSE(l.entries[2].directory);
  EXPECT_EQ(l.entries[3].size, 5u);
}

TEST_F(FileListing, SeveralExtensionsAndNoFilter) {
  EXPECT_EQ(names(listDirectory(dir_.string(), {".cplog", ".cpmap"})),
            (std::vector<std::string>{"Art", "worlds", "map.cpmap", "run.cplog"}));
  EXPECT_EQ(listDirectory(dir_.string(), {}).entries.size(), 8u);         // 2 directories, 6 files, no dot names
  EXPECT_EQ(listDirectory(dir_.string(), {}, true).entries.size(), 10u);  // and .cache, .hidden.json
}

TEST_F(FileListing, ExtensionMatchIgnoresCaseAndTakesDoubleExtensions) {
  EXPECT_TRUE(matchesExtension("A.JSON", {".json"}));
  EXPECT_TRUE(matchesExtension("x.tar.gz", {".tar.gz"}));
  EXPECT_FALSE(matchesExtension("x.gz", {".tar.gz"}));
  EXPECT_FALSE(matchesExtension(".json", {".json"}));  // a name must be more than the extension
  EXPECT_FALSE(matchesExtension("json", {".json"}));
  EXPECT_TRUE(matchesExtension("anything", {}));
}

TEST_F(FileListing, MissingDirectoryOrAFileIsAnErrorNotAnException) {
  const DirectoryListing missing = listDirectory((dir_ / "nope").string(), {});
  EXPECT_TRUE(missing.entries.empty());
  EXPECT_NE(missing.error.find("no such directory"), std::string::npos) << missing.error;
  const DirectoryListing file = listDirectory((dir_ / "b.json").string(), {});
  EXPECT_NE(file.error.find("not a directory"), std::string::npos) << file.error;
}

TEST_F(FileListing, ParentOfADirectoryAndOfTheRoot) {
  EXPECT_EQ(parentDirectory((dir_ / "worlds").string()), dir_.string());
  EXPECT_EQ(parentDirectory((dir_ / "worlds/").string()), dir_.string());
  EXPECT_EQ(parentDirectory((dir_ / "worlds/../Art").string()), dir_.string());
  EXPECT_EQ(parentDirectory("/"), "/");
  EXPECT_EQ(absolutePath((dir_ / "worlds/./../b.json").string()), (dir_ / "b.json").string());
}

TEST_F(FileListing, TypedPathsAreDirectoriesFilesOrMissingRelativeToTheListedDirectory) {
  const PathChoice d = resolveTypedPath("worlds", dir_.string());
  EXPECT_EQ(d.kind, PathChoice::Kind::Directory);
  EXPECT_EQ(d.path, (dir_ / "worlds").string());
  const PathChoice f = resolveTypedPath((dir_ / "b.json").string(), "/");
  EXPECT_EQ(f.kind, PathChoice::Kind::File);
  EXPECT_EQ(f.path, (dir_ / "b.json").string());
  const PathChoice m = resolveTypedPath("worlds/../new.json", dir_.string());
  EXPECT_EQ(m.kind, PathChoice::Kind::Missing);
  EXPECT_EQ(m.path, (dir_ / "new.json").string());
}

}  // namespace
}  // namespace cp::views
