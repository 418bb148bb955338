#include "chromaplan/plan/path_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "chromaplan/world/footprint.hpp"

namespace cp {

PathPlanner::PathPlanner(const World& world, const PathPlannerOptions& opt) : opt_(opt) {
  const double hx = world.field.length / 2 + world.field.border, hy = world.field.width / 2 + world.field.border;
  x0_ = -hx;
  y0_ = -hy;
  nx_ = static_cast<int>(std::ceil(2 * hx / opt.cell));
  ny_ = static_cast<int>(std::ceil(2 * hy / opt.cell));

  // Solid things, by the body collider's rule (core/robot/collision.cpp): every object but
  // lines and the carpet; vertical regions by their base, cylinders (billboards) as discs.
  // Raised flat regions (a table top) block their whole footprint too; flat regions on the
  // floor (rugs, lines) are walked over.
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segs;
  std::vector<std::pair<Eigen::Vector2d, double>> discs;
  for (size_t oi = 0; oi < world.objects.size(); ++oi) {
    const ObjectKind kind = world.objects[oi].kind;
    if (kind == ObjectKind::Line || kind == ObjectKind::Carpet) continue;
    for (size_t r = 0; r < world.objects[oi].regions.size(); ++r) {
      const PlacedRegion p = world.place(static_cast<int>(oi), static_cast<int>(r));
      const Eigen::Vector2d c = p.center.head<2>(), u = p.u.head<2>() * p.width / 2;
      if (p.billboard) {
        discs.push_back({c, p.width / 2});
      } else if (std::abs(p.normal.z()) <= 0.7) {
        segs.push_back({c - u, c + u});
      } else if (p.center.z() > 0.05) {
        const Eigen::Vector2d v = p.v.head<2>() * p.height / 2;
        segs.push_back({c - u - v, c + u - v});
        segs.push_back({c - u + v, c + u + v});
        segs.push_back({c - u - v, c - u + v});
        segs.push_back({c + u - v, c + u + v});
      }
    }
  }
  dist_.assign(static_cast<size_t>(nx_) * ny_, 0.0f);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const Eigen::Vector2d q = centre(i, j);
      double d = std::min(hx - std::abs(q.x()), hy - std::abs(q.y()));
      for (const auto& sg : segs) d = std::min(d, pointSegmentDistance(q, sg.first, sg.second));
      for (const auto& dc : discs) d = std::min(d, (q - dc.first).norm() - dc.second);
      dist_[j * nx_ + i] = static_cast<float>(std::max(0.0, d));
    }
  // Connected components of the free cells at the robot radius (8-connected, as A* moves).
  comp_.assign(dist_.size(), -1);
  int label = 0;
  std::vector<int> stack;
  for (int s0 = 0; s0 < nx_ * ny_; ++s0) {
    if (comp_[s0] >= 0 || occupied(s0 % nx_, s0 / nx_, opt_.robotRadius)) continue;
    comp_[s0] = label;
    stack.push_back(s0);
    while (!stack.empty()) {
      const int cidx = stack.back();
      stack.pop_back();
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int ni = cidx % nx_ + di, nj = cidx / nx_ + dj;
          if (occupied(ni, nj, opt_.robotRadius) || comp_[nj * nx_ + ni] >= 0) continue;
          comp_[nj * nx_ + ni] = label;
          stack.push_back(nj * nx_ + ni);
        }
    }
    ++label;
  }
}

int PathPlanner::ix(double x) const {
  return static_cast<int>(std::floor((x - x0_) / opt_.cell));
}
int PathPlanner::iy(double y) const {
  return static_cast<int>(std::floor((y - y0_) / opt_.cell));
}
Eigen::Vector2d PathPlanner::centre(int i, int j) const {
  return {x0_ + (i + 0.5) * opt_.cell, y0_ + (j + 0.5) * opt_.cell};
}

bool PathPlanner::free(const Eigen::Vector2d& p, double clearance) const {
  return !occupied(ix(p.x()), iy(p.y()), c(clearance));
}

double PathPlanner::clearanceAt(const Eigen::Vector2d& p) const {
  const int i = ix(p.x()), j = iy(p.y());
  return i < 0 || j < 0 || i >= nx_ || j >= ny_ ? 0.0 : dist_[j * nx_ + i];
}

int PathPlanner::component(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d q = nearestFree(p);
  const int i = ix(q.x()), j = iy(q.y());
  return i < 0 || j < 0 || i >= nx_ || j >= ny_ ? -1 : comp_[j * nx_ + i];
}

bool PathPlanner::connected(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const int ca = component(a);
  return ca >= 0 && ca == component(b);
}

Eigen::Vector2d PathPlanner::nearestFree(const Eigen::Vector2d& p, double clearance) const {
  const double cl = c(clearance);
  if (free(p, cl)) return p;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d out = p;
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      if (!occupied(i, j, cl)) {
        double d = (centre(i, j) - p).squaredNorm();
        if (d < best) {
          best = d;
          out = centre(i, j);
        }
      }
  return out;
}

bool PathPlanner::segmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double clearance) const {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (opt_.cell * 0.5))));
  for (int k = 0; k <= n; ++k)
    if (!free(a + (b - a) * (static_cast<double>(k) / n), clearance)) return false;
  return true;
}

double PathPlanner::pathLength(const std::vector<Eigen::Vector2d>& path) const {
  double L = 0;
  for (size_t i = 1; i < path.size(); ++i) L += (path[i] - path[i - 1]).norm();
  return L;
}

std::vector<Eigen::Vector2d> PathPlanner::plan(const Eigen::Vector2d& from, const Eigen::Vector2d& toIn,
                                               double clearance) const {
  const double cl = c(clearance);
  const Eigen::Vector2d to = nearestFree(toIn, cl);
  // Leaving an obstacle (the robot slipped into an inflated zone): start from the nearest free cell.
  const Eigen::Vector2d start = free(from, cl) ? from : nearestFree(from, cl);
  if (segmentFree(start, to, cl)) {
    std::vector<Eigen::Vector2d> p{from};
    if ((start - from).norm() > 1e-9) p.push_back(start);
    p.push_back(to);
    return p;
  }
  const int si = std::clamp(ix(start.x()), 0, nx_ - 1), sj = std::clamp(iy(start.y()), 0, ny_ - 1);
  const int gi = std::clamp(ix(to.x()), 0, nx_ - 1), gj = std::clamp(iy(to.y()), 0, ny_ - 1);
  const size_t N = static_cast<size_t>(nx_) * ny_;
  std::vector<double> g(N, std::numeric_limits<double>::infinity());
  std::vector<int> parent(N, -1);
  using Node = std::pair<double, int>;
  std::priority_queue<Node, std::vector<Node>, std::greater<Node>> open;
  auto h = [&](int i, int j) { return std::hypot(i - gi, j - gj); };
  const int s = sj * nx_ + si, goal = gj * nx_ + gi;
  g[s] = 0;
  open.push({h(si, sj), s});
  static const int di[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    auto [f, c] = open.top();
    open.pop();
    if (c == goal) break;
    const int ci = c % nx_, cj = c / nx_;
    if (f - h(ci, cj) > g[c] + 1e-9) continue;  // stale entry
    for (int k = 0; k < 8; ++k) {
      const int ni = ci + di[k], nj = cj + dj[k];
      if (occupied(ni, nj, cl)) continue;
      const int n = nj * nx_ + ni;
      const double ng = g[c] + (k < 4 ? 1.0 : std::sqrt(2.0));
      if (ng < g[n]) {
        g[n] = ng;
        parent[n] = c;
        open.push({ng + h(ni, nj), n});
      }
    }
  }
  if (parent[goal] < 0 && goal != s) return {};
  std::vector<Eigen::Vector2d> cells;
  for (int c = goal; c >= 0; c = parent[c]) cells.push_back(centre(c % nx_, c / nx_));
  std::reverse(cells.begin(), cells.end());
  cells.front() = start;
  cells.back() = to;
  // Shortcut: keep a waypoint only where the straight line to the next kept one is blocked.
  std::vector<Eigen::Vector2d> out{from};
  if ((start - from).norm() > 1e-9) out.push_back(start);
  size_t a = 0;
  while (a + 1 < cells.size()) {
    size_t b = cells.size() - 1;
    while (b > a + 1 && !segmentFree(cells[a], cells[b], cl)) --b;
    out.push_back(cells[b]);
    a = b;
  }
  return out;
}

}  // namespace cp
