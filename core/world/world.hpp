// The world model: field, color palette, color-coded objects made of planar
// rectangular regions, the robot's start pose and the learning schedule.
// The planner receives only this (positions, sizes, color labels), never pixels.
//
// Frame: metres, origin at the field centre, +x towards the yellow goal, +y to
// the left of +x, z up. Angles inside the program are radians; files use degrees.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace cp {

struct Pose2 {
  double x = 0, y = 0, theta = 0;  // metres, radians (CCW from +x)
};

// A surface color. `reflectance` is the linear-RGB albedo under white light; the
// simulator turns it into pixels. `display` is how tools draw the label.
struct ColorDef {
  std::string name;
  Eigen::Vector3d reflectance{0.5, 0.5, 0.5};
  std::array<uint8_t, 3> display{128, 128, 128};
  // Background colors are rendered (clutter, furniture nobody models) but carry
  // no ground-truth label: their pixels are label 0, "background/unknown".
  bool background = false;
};

// A planar rectangle of one color, in object-local coordinates.
//  - `offset`: centre relative to the object origin (object frame: x forward).
//  - `yaw`: rotation about z relative to the object (radians).
//  - `tilt`: 0 = vertical, facing +x_local after yaw; pi/2 = lying flat, facing up.
//  - `width` spans the local horizontal axis, `height` the other in-plane axis.
//  - `billboard`: always turns its face to the viewer (models a cylinder band,
//    such as a beacon's, whose silhouette is a rectangle from every side).
struct RegionDef {
  std::string color;
  int colorIndex = -1;  // index into World::colors, resolved on load
  Eigen::Vector3d offset{0, 0, 0};
  double yaw = 0;
  double tilt = 0;
  double width = 0.1, height = 0.1;
  bool billboard = false;
};

enum class ObjectKind { Goal, Beacon, Line, Border, Carpet, Ball, Panel, Furniture, Clutter, Other };

const char* toString(ObjectKind k);
std::optional<ObjectKind> objectKindFromString(const std::string& s);

struct WorldObject {
  std::string id;
  ObjectKind kind = ObjectKind::Other;
  Pose2 pose;  // object origin on the ground plane
  std::vector<RegionDef> regions;
  // Landmarks are candidates for learning and localization and take part in the
  // 600 mm / 90-degree constraint checks; lines, borders, carpet and clutter don't.
  bool landmark() const;
  // Clutter is rendered but has no label in ground truth (background/unknown).
  bool labelled() const { return kind != ObjectKind::Clutter; }
};

// A region placed in the world: corner basis + centre. u spans width, v spans height.
struct PlacedRegion {
  int objectIndex = -1;
  int regionIndex = -1;
  int colorIndex = -1;
  Eigen::Vector3d center, u, v, normal;  // u,v are unit vectors
  double width = 0, height = 0;
  bool billboard = false;
};

struct Field {
  double length = 4.4, width = 2.9;  // playing area inside the lines
  double border = 0.3;               // carpet margin from the outer line to the wall
  double wallHeight = 0.1;
};

// The paper's Time[Color] and Ang_th, per color, plus the rotation threshold.
struct LearnSchedule {
  std::vector<std::string> colors;                        // order is the user's list; the planner picks greedily
  std::vector<double> timeLimit;                          // seconds of robot time per color
  double rotationThreshold = 2 * 3.14159265358979323846;  // Ang_th (radians)
};

// Illumination: ambient plus point/directional lights, overall intensity,
// colour temperature and a linear spatial gradient across the field.
struct Light {
  Eigen::Vector3d position{0, 0, 3};  // metres
  double intensity = 1.0;
  double colorTemperature = 5000;  // kelvin
};
struct Illumination {
  std::string name = "default";
  double ambient = 0.55;
  double ambientTemperature = 5000;
  std::vector<Light> lights;
  double intensity = 1.0;
  Eigen::Vector2d gradient{0, 0};  // fractional change of intensity per metre along x, y
};

// A change of light during a run (issue 10, item 4): at robot time `t` the light
// starts to blend from the one before into the preset `preset`, reaching it after
// `ramp` seconds (0: a step). docs/world-format.md, "illumination_schedule".
struct IlluminationChange {
  double t = 0;        // robot seconds
  std::string preset;  // the name of one of World::illuminations
  double ramp = 0;     // seconds
};

struct World {
  std::string name;
  std::string description;  // what this configuration is for / what makes it hard
  Field field;
  std::vector<ColorDef> colors;
  std::vector<WorldObject> objects;
  Pose2 start;
  LearnSchedule schedule;
  std::vector<Illumination> illuminations;  // first is the default
  // Changes of light during a run, in time order (empty: the light never changes).
  std::vector<IlluminationChange> illuminationSchedule;

  int colorIndex(const std::string& name) const;                    // -1 if absent
  const Illumination& illumination(const std::string& name) const;  // throws InputError if unknown
  std::vector<PlacedRegion> placedRegions() const;
  PlacedRegion place(int objectIndex, int regionIndex) const;
};

// Corners of a region in world coordinates, for a viewer at `eye` (billboards turn to it).
std::array<Eigen::Vector3d, 4> regionCorners(const PlacedRegion& r, const Eigen::Vector3d& eye);

}  // namespace cp
