#pragma once
// Angles and constants shared by every module: one definition of pi instead of one per file.
namespace cp {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

}  // namespace cp
