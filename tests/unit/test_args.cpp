// The argument parser of all three executables (app/common/args.hpp): bad numbers
// and unknown options are usage errors naming the option, never a silent 0.
#include <gtest/gtest.h>

#include "common/args.hpp"

namespace cp::cli {
namespace {

Args parse(const std::vector<std::string>& argv) {
  return Args(argv, {"frame", "at", "seed", "size"}, {"end"});
}

std::string usageError(const std::vector<std::string>& argv, void (*use)(const Args&)) {
  try {
    use(parse(argv));
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(Args, ValuesFlagsAndPositionals) {
  const Args a = parse({"world.json", "--frame", "12", "--at=1.5", "--end", "--seed", "18446744073709551615", "-"});
  EXPECT_EQ(a.positional(), (std::vector<std::string>{"world.json", "-"}));
  EXPECT_EQ(a.getInt("frame", 0), 12);
  EXPECT_DOUBLE_EQ(a.getDouble("at", 0), 1.5);
  EXPECT_EQ(a.getU64("seed", 0), 18446744073709551615ull);
  EXPECT_TRUE(a.has("end"));
  EXPECT_EQ(a.getInt("missing-is-fallback", 7), 7);
}

TEST(Args, BadNumbersNameTheOption) {
  auto frame = [](const Args& a) { a.getInt("frame", 0); };
  auto at = [](const Args& a) { a.getDouble("at", 0); };
  auto seed = [](const Args& a) { a.getU64("seed", 0); };
  EXPECT_NE(usageError({"--frame", "abc"}, frame).find("--frame"), std::string::npos);
  EXPECT_NE(usageError({"--frame", "12abc"}, frame).find("'12abc'"), std::string::npos);
  EXPECT_NE(usageError({"--frame", ""}, frame).find("--frame"), std::string::npos);
  EXPECT_NE(usageError({"--at", "1.5s"}, at).find("--at"), std::string::npos);
  EXPECT_NE(usageError({"--at", "nan"}, at).find("--at"), std::string::npos);
  EXPECT_NE(usageError({"--at", "inf"}, at).find("--at"), std::string::npos);
  EXPECT_NE(usageError({"--seed", "-1"}, seed).find("--seed"), std::string::npos);
  EXPECT_NE(usageError({"--seed", " -1"}, seed).find("--seed"), std::string::npos);  // stoull would wrap it
  EXPECT_NE(usageError({"--seed", "18446744073709551616"}, seed).find("--seed"), std::string::npos);
}

TEST(Args, SizeIsWxHWithinBounds) {
  auto size = [](const Args& a) { a.getSize("size", {1, 1}, 64, 8192); };
  EXPECT_EQ(parse({"--size", "640x480"}).getSize("size", {1, 1}, 64, 8192).w, 640);
  EXPECT_EQ(parse({"--size", "640x480"}).getSize("size", {1, 1}, 64, 8192).h, 480);
  EXPECT_EQ(parse({}).getSize("size", {3, 4}, 64, 8192).h, 4);
  for (const char* bad : {"640", "640x", "x480", "640x480x3", "63x480", "640x9000", "axb", "640X480"})
    EXPECT_NE(usageError({"--size", bad}, size).find("--size"), std::string::npos) << bad;
}

TEST(Args, UnknownOptionsAndMissingValues) {
  auto none = [](const Args&) {};
  EXPECT_NE(usageError({"--bogus"}, none).find("--bogus"), std::string::npos);
  EXPECT_NE(usageError({"-x"}, none).find("-x"), std::string::npos);
  EXPECT_NE(usageError({"--frame"}, none).find("--frame"), std::string::npos);
  EXPECT_NE(usageError({"--end=1"}, none).find("--end"), std::string::npos);
  EXPECT_EQ(usageError({"-5"}, none), "");  // a negative number is a positional
  EXPECT_TRUE(parse({"--help"}).wantsHelp());
}

TEST(Args, WholeStringNumbers) {
  EXPECT_EQ(parseLong("-3"), -3);
  EXPECT_FALSE(parseLong("3.0"));
  EXPECT_FALSE(parseLong(""));
  EXPECT_EQ(parseU64("42"), 42u);
  EXPECT_FALSE(parseU64("4 2"));
  EXPECT_DOUBLE_EQ(*parseDouble("-0.25"), -0.25);
  EXPECT_FALSE(parseDouble("1e999"));
}

}  // namespace
}  // namespace cp::cli
