// The reference renderer: one ray per sub-sample against every surface, exact lighting
// per sub-sample, then the same sensor pipeline as render(). For tests and benchmarks.
#include <cmath>

#include "chromaplan/sim/camera_simulator_impl.hpp"

namespace cp {

using namespace sim::detail;

void CameraSimulator::renderReference(const Camera& camera0, const CameraMotion& motion, uint64_t frameSeed,
                                      cv::Mat& ycbcr, cv::Mat* labels) const {
  const Scene& m = impl_->scene;
  const Camera camera = jitteredCamera(camera0, motion);
  const CameraIntrinsics& k = camera.intrinsics();
  const int S = cfg_.supersample, Wp = k.width, Hp = k.height;
  Scratch& s = scratch();
  s.lin.assign(static_cast<size_t>(Wp) * Hp * 3, 0.0f);
  setupFrame(m, camera, s);
  if (labels) labels->create(Hp, Wp, CV_8UC1);
  const double fx = k.fx(), fy = k.fy(), cx = k.cx(), cy = k.cy();
  const Eigen::Matrix3d& R = camera.pose().R;
  const Eigen::Vector3d& t = camera.pose().t;
  const int nss = S * S, centre = (S / 2) * S + S / 2;
  uint8_t lab[16];
  for (int y = 0; y < Hp; ++y)
    for (int x = 0; x < Wp; ++x) {
      double acc[3] = {0, 0, 0};
      for (int a = 0; a < S; ++a)
        for (int b = 0; b < S; ++b) {
          const double u = x + (b + 0.5) / S, v = y + (a + 0.5) / S;
          const double dxn = (u - cx) / fx, dyn = (v - cy) / fy;  // ray (dxn, dyn, 1) in camera space
          int best = -1;
          double bestW = 0, bestZ = 0;
          for (size_t i = 0; i < m.prims.size(); ++i) {
            const FramePrim& f = s.fprims[i];
            if (!f.valid) continue;
            const double den = f.n.x * dxn + f.n.y * dyn + f.n.z;
            if (std::abs(den) < 1e-12) continue;
            const double z = f.dd / den;
            if (z < kNear) continue;
            const double w = m.prims[i].bias / z;
            if (w <= bestW) continue;
            const double P[3] = {dxn * z - f.oc.x, dyn * z - f.oc.y, z - f.oc.z};
            const double ps = P[0] * f.uc.x + P[1] * f.uc.y + P[2] * f.uc.z;
            const double pt = P[0] * f.wc.x + P[1] * f.wc.y + P[2] * f.wc.z;
            // Inside the convex polygon (either winding).
            int pos = 0, neg = 0;
            for (int j = 0; j < f.nv; ++j) {
              const V2& p0 = f.poly2[j];
              const V2& p1 = f.poly2[(j + 1) % f.nv];
              const double cr = (p1.x - p0.x) * (pt - p0.y) - (p1.y - p0.y) * (ps - p0.x);
              pos += cr > 0;
              neg += cr < 0;
            }
            if (pos && neg) continue;
            best = static_cast<int>(i);
            bestW = w;
            bestZ = z;
          }
          if (best < 0) {
            lab[a * S + b] = 0;
            continue;
          }
          const Eigen::Vector3d pw = R * Eigen::Vector3d(dxn * bestZ, dyn * bestZ, bestZ) + t;
          const Eigen::Vector3d e = m.irradiance(pw, s.fprims[best].visibleNormal);
          const Prim& p = m.prims[best];
          for (int c = 0; c < 3; ++c) acc[c] += p.refl[c] * e[c];
          lab[a * S + b] = p.label;
        }
      const size_t pix = static_cast<size_t>(y) * Wp + x;
      for (int c = 0; c < 3; ++c) s.lin[c * static_cast<size_t>(Wp) * Hp + pix] = static_cast<float>(acc[c] / nss);
      if (labels) labels->at<uint8_t>(y, x) = voteLabel(lab, nss, centre);
    }
  finishFrame(impl_->sensor, m.serial, cfg_, Wp, Hp, blurPixels(camera, motion), frameSeed, s, ycbcr);
}

}  // namespace cp
