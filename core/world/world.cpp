#include "chromaplan/world/world.hpp"

#include <cmath>

#include "chromaplan/util/errors.hpp"

namespace cp {

namespace {
struct KindName {
  ObjectKind kind;
  const char* name;
};
constexpr KindName kKindNames[] = {
    {ObjectKind::Goal, "goal"},     {ObjectKind::Beacon, "beacon"},       {ObjectKind::Line, "line"},
    {ObjectKind::Border, "border"}, {ObjectKind::Carpet, "carpet"},       {ObjectKind::Ball, "ball"},
    {ObjectKind::Panel, "panel"},   {ObjectKind::Furniture, "furniture"}, {ObjectKind::Clutter, "clutter"},
    {ObjectKind::Other, "other"},
};
}  // namespace

const char* toString(ObjectKind k) {
  for (const auto& kn : kKindNames)
    if (kn.kind == k) return kn.name;
  return "other";
}

std::optional<ObjectKind> objectKindFromString(const std::string& s) {
  for (const auto& kn : kKindNames)
    if (s == kn.name) return kn.kind;
  return std::nullopt;
}

bool WorldObject::landmark() const {
  switch (kind) {
    case ObjectKind::Goal:
    case ObjectKind::Beacon:
    case ObjectKind::Ball:
    case ObjectKind::Panel:
    case ObjectKind::Furniture:
    case ObjectKind::Other:
      return true;
    default:
      return false;
  }
}

int World::colorIndex(const std::string& n) const {
  for (size_t i = 0; i < colors.size(); ++i)
    if (colors[i].name == n) return static_cast<int>(i);
  return -1;
}

const Illumination& World::illumination(const std::string& n) const {
  if (illuminations.empty()) {
    static const Illumination kDefault;
    if (n.empty() || n == "default") return kDefault;
  }
  if (n.empty()) return illuminations.front();
  for (const auto& il : illuminations)
    if (il.name == n) return il;
  std::string known;
  for (const auto& il : illuminations) known += (known.empty() ? "" : ", ") + il.name;
  throw InputError("world '" + name + "': unknown illumination '" + n + "' (known: " + known + ")");
}

PlacedRegion World::place(int objectIndex, int regionIndex) const {
  const WorldObject& o = objects.at(objectIndex);
  const RegionDef& r = o.regions.at(regionIndex);
  PlacedRegion p;
  p.objectIndex = objectIndex;
  p.regionIndex = regionIndex;
  p.colorIndex = r.colorIndex;
  p.width = r.width;
  p.height = r.height;
  p.billboard = r.billboard;
  const double c = std::cos(o.pose.theta), s = std::sin(o.pose.theta);
  p.center = Eigen::Vector3d(o.pose.x + c * r.offset.x() - s * r.offset.y(),
                             o.pose.y + s * r.offset.x() + c * r.offset.y(), r.offset.z());
  const double yaw = o.pose.theta + r.yaw;
  const Eigen::Vector3d facing(std::cos(yaw), std::sin(yaw), 0);  // outward normal when vertical
  const Eigen::Vector3d side(-std::sin(yaw), std::cos(yaw), 0);   // horizontal in-plane axis
  const Eigen::Vector3d up(0, 0, 1);
  // Tilt rotates the plane about `side`: tilt 0 -> normal=facing, v=up; tilt pi/2 -> normal=up, v=-facing.
  const double ct = std::cos(r.tilt), st = std::sin(r.tilt);
  p.normal = ct * facing + st * up;
  p.v = -st * facing + ct * up;
  p.u = side;
  return p;
}

std::vector<PlacedRegion> World::placedRegions() const {
  std::vector<PlacedRegion> out;
  for (size_t i = 0; i < objects.size(); ++i)
    for (size_t j = 0; j < objects[i].regions.size(); ++j)
      out.push_back(place(static_cast<int>(i), static_cast<int>(j)));
  return out;
}

std::array<Eigen::Vector3d, 4> regionCorners(const PlacedRegion& r, const Eigen::Vector3d& eye) {
  Eigen::Vector3d u = r.u, v = r.v;
  if (r.billboard) {
    // Turn about the vertical axis to face the eye (a cylinder's silhouette).
    Eigen::Vector3d d(eye.x() - r.center.x(), eye.y() - r.center.y(), 0);
    const double n = d.norm();
    if (n > 1e-9) {
      d /= n;
      u = Eigen::Vector3d(-d.y(), d.x(), 0);
      v = Eigen::Vector3d(0, 0, 1);
    }
  }
  const Eigen::Vector3d hu = u * (r.width / 2), hv = v * (r.height / 2);
  return {r.center - hu - hv, r.center + hu - hv, r.center + hu + hv, r.center - hu + hv};
}

}  // namespace cp
