// chromaplan-image-compare: screenshot comparison for the snapshot tests.
//
//   chromaplan-image-compare BASELINE ACTUAL --threshold T [--diff DIFF.png]
//                            [--expect-different] [--perturb-actual N]
//
// Metric: VTK's vtkImageDifference (what vtkTesting::RegressionTest uses):
// per-pixel colour difference with a small tolerance for 1-pixel shifts and
// anti-aliasing, summed and thresholded; the "thresholded error" is compared to
// T (0.15 tolerates AA noise but catches a 3x3 block change). Sizes must match.
// Exit 0: same within T (or, with --expect-different, rejected as expected).
// --perturb-actual N paints an NxN magenta block into ACTUAL first (metric self-test).
#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

vtkSmartPointer<vtkImageData> readPng(const std::string& path) {
  if (!std::filesystem::exists(path)) return nullptr;
  vtkNew<vtkPNGReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->DeepCopy(r->GetOutput());
  return img;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: chromaplan-image-compare BASELINE ACTUAL --threshold T [--diff D.png] "
                 "[--expect-different] [--perturb-actual N]\n");
    return 2;
  }
  const std::string baseline = argv[1], actual = argv[2];
  double threshold = 0.15;
  std::string diffPath;
  bool expectDifferent = false;
  int perturb = 0;
  for (int i = 3; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--threshold" && i + 1 < argc)
      threshold = std::atof(argv[++i]);
    else if (s == "--diff" && i + 1 < argc)
      diffPath = argv[++i];
    else if (s == "--expect-different")
      expectDifferent = true;
    else if (s == "--perturb-actual" && i + 1 < argc)
      perturb = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "chromaplan-image-compare: bad argument %s\n", s.c_str());
      return 2;
    }
  }
  auto a = readPng(baseline);
  if (!a) {
    std::fprintf(stderr, "missing baseline %s\n", baseline.c_str());
    return 3;
  }
  auto b = readPng(actual);
  if (!b) {
    std::fprintf(stderr, "missing image %s\n", actual.c_str());
    return 3;
  }
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  bool same = da[0] == db[0] && da[1] == db[1] && a->GetNumberOfScalarComponents() == b->GetNumberOfScalarComponents();
  double err = 1e9;
  if (same && perturb > 0) {
    const int nc = b->GetNumberOfScalarComponents();
    auto* p = static_cast<unsigned char*>(b->GetScalarPointer());
    const int x0 = db[0] / 2, y0 = db[1] / 2;
    for (int y = y0; y < y0 + perturb && y < db[1]; ++y)
      for (int x = x0; x < x0 + perturb && x < db[0]; ++x) {
        unsigned char* px = p + (static_cast<size_t>(y) * db[0] + x) * nc;
        px[0] = 255;
        px[1] = 0;
        if (nc > 2) px[2] = 255;
      }
    b->Modified();
  }
  if (same) {
    vtkNew<vtkImageDifference> d;
    d->SetInputData(b);
    d->SetImageData(a);
    d->SetThreshold(16);  // per-channel slack; the default used by vtkTesting
    d->Update();
    err = d->GetThresholdedError();
    same = err <= threshold;
    if (!diffPath.empty() && !same) {
      vtkNew<vtkPNGWriter> w;
      w->SetFileName(diffPath.c_str());
      w->SetInputConnection(d->GetOutputPort());
      w->Write();
    }
    std::printf("thresholded error %.4f (threshold %.4f): %s\n", err, threshold, same ? "match" : "DIFFERENT");
  } else {
    std::printf("size mismatch: baseline %dx%d, actual %dx%d\n", da[0], da[1], db[0], db[1]);
  }
  if (expectDifferent) {
    if (same) {
      std::fprintf(stderr, "negative test: the comparison accepted an image it must reject\n");
      return 1;
    }
    std::printf("negative test: rejected as expected\n");
    return 0;
  }
  return same ? 0 : 1;
}
