#include "chromaplan/color/regions.hpp"

#include <cstring>
#include <stdexcept>

namespace cp::color {

namespace {

struct Run {
  int row, x0, x1;  // inclusive columns
  Label label;
  int parent;
};

int findRoot(std::vector<Run>& runs, int i) {
  int r = i;
  while (runs[r].parent != r) r = runs[r].parent;
  while (runs[i].parent != r) {  // path compression
    int next = runs[i].parent;
    runs[i].parent = r;
    i = next;
  }
  return r;
}

// The root is always the lower run index, i.e. the component's first run in
// raster order, which gives the documented output order for free.
void unite(std::vector<Run>& runs, int a, int b) {
  a = findRoot(runs, a);
  b = findRoot(runs, b);
  if (a == b) return;
  if (a < b)
    runs[b].parent = a;
  else
    runs[a].parent = b;
}

// The first column from e on (at most cols) whose label is not l. Eight labels per step
// where the byte order allows: the byte-by-byte scan was half of findRegions, which runs
// on every image a learning run segments.
int runEnd(const uint8_t* p, int e, int cols, uint8_t l) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  const uint64_t pattern = 0x0101010101010101ull * l;
  for (; e + 8 <= cols; e += 8) {
    uint64_t w;
    std::memcpy(&w, p + e, sizeof w);
    // The lowest differing byte is the first differing label (little-endian).
    if (const uint64_t diff = w ^ pattern) return e + __builtin_ctzll(diff) / 8;
  }
#endif
  while (e < cols && p[e] == l) ++e;
  return e;
}

}  // namespace

std::vector<Region> findRegions(const cv::Mat& labels, int connectivity) {
  if (labels.type() != CV_8UC1) throw std::invalid_argument("findRegions: expected CV_8UC1 labels");
  if (connectivity != 4 && connectivity != 8) throw std::invalid_argument("findRegions: connectivity must be 4 or 8");
  // 8-connectivity lets runs touch diagonally: widen the overlap test by one column.
  const int slack = connectivity == 8 ? 1 : 0;

  std::vector<Run> runs;
  runs.reserve(static_cast<size_t>(labels.rows) * 8);
  std::vector<int> rowStart(static_cast<size_t>(labels.rows) + 1, 0);
  for (int y = 0; y < labels.rows; ++y) {
    rowStart[y] = static_cast<int>(runs.size());
    const uint8_t* p = labels.ptr<uint8_t>(y);
    int x = 0;
    while (x < labels.cols) {
      const uint8_t l = p[x];
      const int e = runEnd(p, x + 1, labels.cols, l);
      if (l != 0) runs.push_back({y, x, e - 1, l, static_cast<int>(runs.size())});
      x = e;
    }
  }
  rowStart[labels.rows] = static_cast<int>(runs.size());

  // Merge each row with the previous one by a two-pointer sweep over both run lists.
  for (int y = 1; y < labels.rows; ++y) {
    int a = rowStart[y - 1], aEnd = rowStart[y];
    int b = rowStart[y], bEnd = rowStart[y + 1];
    while (a < aEnd && b < bEnd) {
      const Run& ra = runs[a];
      const Run& rb = runs[b];
      if (ra.label == rb.label && ra.x0 <= rb.x1 + slack && rb.x0 <= ra.x1 + slack) unite(runs, a, b);
      // Advance whichever run ends first; the other may still touch the next run.
      // On equal ends with 8-connectivity both successors can touch diagonally:
      // test (ra, rb+1) here because advancing a drops ra from the sweep.
      if (ra.x1 == rb.x1 && slack && b + 1 < bEnd) {
        const Run& rn = runs[b + 1];
        if (rn.label == ra.label && rn.x0 <= ra.x1 + slack) unite(runs, a, b + 1);
      }
      if (ra.x1 <= rb.x1)
        ++a;
      else
        ++b;
    }
  }

  std::vector<Region> out;
  std::vector<int> regionOf(runs.size(), -1);
  std::vector<int64_t> sumX, sumY;
  for (int i = 0; i < static_cast<int>(runs.size()); ++i) {
    const int root = findRoot(runs, i);
    const Run& r = runs[i];
    int ri = regionOf[root];
    if (ri < 0) {
      ri = regionOf[root] = static_cast<int>(out.size());
      Region reg;
      reg.label = r.label;
      reg.x = r.x0;
      reg.y = r.row;
      reg.firstX = r.x0;
      reg.width = 0;   // used as max x until finalised
      reg.height = 0;  // used as max y
      out.push_back(reg);
      sumX.push_back(0);
      sumY.push_back(0);
    }
    Region& reg = out[ri];
    const int64_t len = r.x1 - r.x0 + 1;
    reg.area += len;
    sumX[ri] += (static_cast<int64_t>(r.x0) + r.x1) * len / 2;  // sum of x0..x1 (always integral)
    sumY[ri] += static_cast<int64_t>(r.row) * len;
    if (r.x0 < reg.x) reg.x = r.x0;
    if (r.x1 > reg.width) reg.width = r.x1;
    if (r.row > reg.height) reg.height = r.row;
  }
  for (size_t i = 0; i < out.size(); ++i) {
    Region& reg = out[i];
    reg.width = reg.width - reg.x + 1;
    reg.height = reg.height - reg.y + 1;
    reg.cx = static_cast<double>(sumX[i]) / static_cast<double>(reg.area);
    reg.cy = static_cast<double>(sumY[i]) / static_cast<double>(reg.area);
  }
  return out;
}

}  // namespace cp::color
