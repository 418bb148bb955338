// The real-photo benchmark on the bundled HULKs frames (assets/samples/hulks-spl,
// CC BY 4.0): every method runs on the same pixels, the peers reach what
// scikit-learn's estimators reach on them (GaussianNB 97.6%, QDA 98.2% with
// field and line only), and learn-regions' labelled-pixel learner holds issue
// 10's accuracy target against them. The test frames were never used to fit.
#include <gtest/gtest.h>

#include <algorithm>

#include "chromaplan/eval/photo_benchmark.hpp"

namespace {

TEST(RealPhotos, LabelledPixelLearnerMatchesTheBestPeerOnTheTestFrames) {
  const auto data = cp::loadPhotoDataset(std::string(CHROMAPLAN_SOURCE_DIR) + "/assets/samples/hulks-spl");
  ASSERT_EQ(data.train.size(), 10u);
  ASSERT_EQ(data.test.size(), 10u);
  const auto r = cp::runPhotoBenchmark(data);
  std::map<std::string, const cp::PhotoMethodScore*> by;
  for (const auto& m : r.methods) {
    EXPECT_EQ(m.frames.size(), 10u) << m.method;
    EXPECT_GT(m.scored(), 1000000) << m.method;
    by[m.method] = &m;
  }
  ASSERT_EQ(by.size(), 7u);
  EXPECT_GT(by.at("Gaussian naive Bayes")->accuracy(), 0.96);
  EXPECT_GT(by.at("QDA")->accuracy(), 0.97);
  EXPECT_GT(by.at("3D histogram")->accuracy(), 0.93);

  // Issue 10's target: within half a point of the best peer, and no frame with
  // field below 90%.
  double bestPeer = 0;
  for (const char* peer : {"Gaussian naive Bayes", "QDA", "OpenCV NormalBayesClassifier", "3D histogram"})
    bestPeer = std::max(bestPeer, by.at(peer)->accuracy());
  const cp::PhotoMethodScore& ours = *by.at("chromaplan");
  EXPECT_GE(ours.accuracy(), bestPeer - 0.005);
  for (const auto& f : ours.frames)
    if (f.hasField) {
      EXPECT_GE(static_cast<double>(f.correct) / f.scored, 0.90) << f.frame;
    }
  EXPECT_GT(ours.accuracy(), by.at("paper's rule (learn-regions before)")->accuracy() + 0.05);
  EXPECT_NE(ours.models.find("green"), std::string::npos);

  // Negative samples ('others' as unknown) keep most of the audience and boards
  // unlabelled where the plain learner labels nearly all of them.
  const cp::PhotoMethodScore& neg = *by.at("chromaplan, others as unknown");
  EXPECT_GT(neg.othersUnlabelled(true), 0.70);
  EXPECT_GT(neg.othersUnlabelled(true), ours.othersUnlabelled(true) + 0.5);
  std::cout << cp::photoBenchmarkMarkdown(r);
}

}  // namespace
