// Shared helpers for tests that run the real `chromaplan` binary: a scratch
// directory per test (so ctest -j can run tests in parallel), running the CLI
// with its stdout/stderr captured to files, and reading files back.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace cp::test {

namespace fs = std::filesystem;

struct CliResult {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string quote(const fs::path& p) {
  return "'" + p.string() + "'";
}

// <test binary dir>/<group>/<current test name>, emptied on first use in a test.
inline fs::path scratchDir(const std::string& group) {
  static std::map<std::string, fs::path> dirs;
  const std::string name = group + "/" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
  auto it = dirs.find(name);
  if (it != dirs.end()) return it->second;
  fs::path p = fs::path(CHROMAPLAN_TEST_BINARY_DIR) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  dirs[name] = p;
  return p;
}

// Runs `chromaplan ARGS` (ARGS already shell-quoted), capturing output in `dir`.
inline CliResult runCli(const std::string& args, const fs::path& dir) {
  const fs::path o = dir / "stdout.txt", e = dir / "stderr.txt";
  const std::string cmd = std::string("'") + CHROMAPLAN_CLI + "' " + args + " >" + quote(o) + " 2>" + quote(e);
  const int st = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

}  // namespace cp::test
