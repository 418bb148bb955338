// Private to core/sim: what a CameraSimulator holds behind its pimpl.
#pragma once

#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/sim/sim_scene.hpp"
#include "chromaplan/sim/sim_sensor.hpp"

namespace cp {

struct CameraSimulator::Impl {
  sim::detail::Scene scene;
  sim::detail::SensorTables sensor;
};

}  // namespace cp
