// --classes parsing shared by learn-regions, score and eval-photos.
#include <gtest/gtest.h>

#include "chromaplan/color/file_io.hpp"
#include "chromaplan/util/errors.hpp"

using cp::color::parseClassList;

TEST(ClassList, SeveralValuesMayNameOneColor) {
  const auto c = parseClassList("1=green,2=white,4=white", "--classes");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.at(2), "white");
  EXPECT_EQ(c.at(4), "white");
}

TEST(ClassList, UnknownAndBackgroundBothMeanLabelZero) {
  const auto c = parseClassList("6=unknown,7=background", "--classes");
  EXPECT_EQ(c.at(6), cp::color::kUnknownClass);
  EXPECT_EQ(c.at(7), cp::color::kUnknownClass);
}

TEST(ClassList, ValueZeroIsRefusedBecauseItMeansNotLabelled) {
  try {
    parseClassList("0=green", "--classes");
    FAIL() << "0=green was accepted";
  } catch (const cp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not labelled"), std::string::npos) << e.what();
  }
}

TEST(ClassList, MalformedEntriesNameTheOption) {
  for (const char* bad : {"1=a,1=b", "x=green", "256=green", "1=", "=green", "1green", "-1=green"}) {
    try {
      parseClassList(bad, "--classes");
      FAIL() << bad << " was accepted";
    } catch (const cp::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--classes", 0), 0u) << e.what();
    }
  }
}
