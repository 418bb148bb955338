#pragma once
// Angles and constants shared by every module: one definition of pi instead of one per file.
#include <cmath>

namespace cp {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

// Angle wrapped into [-pi, pi).
inline double wrapAngle(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

}  // namespace cp
