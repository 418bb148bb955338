// The real-photo benchmark on the bundled HULKs frames (assets/samples/hulks-spl,
// CC BY 4.0): every method runs, and the peers reach what scikit-learn's
// estimators reach on the same pixels (GaussianNB 97.6%, QDA 98.2% with field
// and line only), so the table in docs/results compares against honest peers.
#include <gtest/gtest.h>

#include "chromaplan/eval/photo_benchmark.hpp"

namespace {

TEST(RealPhotos, PeersReachTheirPublishedLevelAndEveryMethodIsScored) {
  const auto data = cp::loadPhotoDataset(std::string(CHROMAPLAN_SOURCE_DIR) + "/assets/samples/hulks-spl");
  ASSERT_EQ(data.train.size(), 10u);
  ASSERT_EQ(data.test.size(), 10u);
  const auto r = cp::runPhotoBenchmark(data);
  ASSERT_EQ(r.methods.size(), 6u);
  std::map<std::string, double> acc;
  for (const auto& m : r.methods) {
    EXPECT_EQ(m.frames.size(), 10u) << m.method;
    EXPECT_GT(m.scored(), 1000000) << m.method;
    acc[m.method] = m.accuracy();
  }
  EXPECT_GT(acc.at("Gaussian naive Bayes"), 0.96);
  EXPECT_GT(acc.at("QDA"), 0.97);
  EXPECT_GT(acc.at("3D histogram"), 0.93);
  std::cout << cp::photoBenchmarkMarkdown(r);
}

}  // namespace
