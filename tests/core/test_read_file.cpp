// The bounded whole-file reader every core file reader uses: regular files only, a size cap.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/read_file.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratchDir() {
  const fs::path d = fs::path(CHROMAPLAN_TEST_BINARY_DIR) / "tmp_read_file";
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string errorOf(const std::string& path, uint64_t limit = cp::kMaxInputFileBytes) {
  try {
    cp::readFileBytes(path, limit);
  } catch (const cp::InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(ReadFile, ReadsRegularFilesExactlyUpToTheLimit) {
  const fs::path d = scratchDir();
  const std::string p = (d / "f.bin").string();
  std::string content(10000, '\0');
  for (size_t i = 0; i < content.size(); ++i) content[i] = static_cast<char>(i * 7);
  std::ofstream(p, std::ios::binary) << content;
  EXPECT_EQ(cp::readFileText(p), content);
  const auto bytes = cp::readFileBytes(p, content.size());  // exactly at the limit
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), content);
  EXPECT_NE(errorOf(p, content.size() - 1).find(p + ": file is 10000 bytes, more than the limit of 9999 bytes"),
            std::string::npos)
      << errorOf(p, content.size() - 1);
  const std::string empty = (d / "empty").string();
  std::ofstream(empty).close();
  EXPECT_TRUE(cp::readFileBytes(empty).empty());
  // A symbolic link to a regular file is a regular file.
  fs::create_symlink(p, d / "link");
  EXPECT_EQ(cp::readFileText((d / "link").string()), content);
}

TEST(ReadFile, RefusesDirectoriesDevicesFifosAndMissingFiles) {
  const fs::path d = scratchDir();
  EXPECT_NE(errorOf(d.string()).find("is a directory, not a file"), std::string::npos) << errorOf(d.string());
  EXPECT_NE(errorOf("/dev/zero").find("is a device"), std::string::npos) << errorOf("/dev/zero");
  EXPECT_NE(errorOf("/dev/null").find("is a device"), std::string::npos);
  const std::string fifo = (d / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(errorOf(fifo).find("is a FIFO"), std::string::npos) << errorOf(fifo);  // and does not block
  EXPECT_THROW(cp::requireRegularFile(fifo), cp::InputError);
  EXPECT_NE(errorOf((d / "nope").string()).find("does not exist"), std::string::npos);
  EXPECT_NO_THROW(cp::requireRegularFile(CHROMAPLAN_SOURCE_DIR "/worlds/default.json"));
}
