// CameraSimulator: builds the scene and the sensor tables once. The fast renderer is in
// sim_rasterizer.cpp (render), the ray caster in sim_reference.cpp (renderReference), the
// sensor pipeline in sim_sensor.cpp and scene building and lighting in sim_scene.cpp.
#include "chromaplan/sim/camera_simulator.hpp"

#include <algorithm>

#include "chromaplan/sim/camera_simulator_impl.hpp"

namespace cp {

CameraSimulator::CameraSimulator(const World& world, const Illumination& light, const SimulatorConfig& cfg)
    : world_(world), cfg_(cfg) {
  cfg_.supersample = std::clamp(cfg_.supersample, 1, 4);
  auto impl = std::make_shared<Impl>();
  impl->scene = sim::detail::buildScene(world_, light, cfg_);
  impl->sensor = sim::detail::buildSensorTables(cfg_);
  impl_ = impl;
}

void CameraSimulator::setLighting(const Illumination& from, const Illumination& to, double weight) {
  if (impl_.use_count() > 1) impl_ = std::make_shared<Impl>(*impl_);
  sim::detail::relight(impl_->scene, from, to, weight, cfg_);
}

}  // namespace cp
