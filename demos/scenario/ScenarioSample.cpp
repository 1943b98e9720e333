// SPDX-License-Identifier: MIT
#include "demos/scenario/ScenarioSample.h"

#include "demos/scenario/ScenarioSimulation.h"
#include "hydro/core/Constants.h"
#include "hydro/stability/CapsizeDetector.h"
#include "plugin/HydroAction.h"

#include <cmath>

namespace hullwave::scenario {

ScenarioSampler::ScenarioSampler(ScenarioSimulation& simulation)
    : sim_(simulation), startG_(simulation.start().toWorld(simulation.massProperties().centreOfGravity)) {}

ScenarioSample ScenarioSampler::sample() const {
  bullet::HydroAction& water = sim_.water();
  bullet::FloatingHull& hull = sim_.hull();
  const auto s = hull.state(water.coordinateSystem(), water.time());
  const Eigen::Matrix3d R = s.pose.rotation.toRotationMatrix();
  ScenarioSample out;
  out.time = water.time();
  out.centreOfGravity = s.centreOfGravityWorld();
  out.roll = radToDeg(CapsizeDetector::heelAngle(s.pose.rotation));
  out.pitch = radToDeg(CapsizeDetector::pitchAngle(s.pose.rotation));
  out.yaw = radToDeg(std::atan2(R(1, 0), R(0, 0)));
  // Surge and sway in the axes of the initial heading, heave relative to rest.
  out.displacement = sim_.heading().conjugate() * (out.centreOfGravity - startG_);
  // Yaw in the summary: the heading change from the start, wrapped to (-180, 180].
  out.yawChange = radToDeg(std::remainder(std::atan2(R(1, 0), R(0, 0)) - sim_.scenario().ship.heading, 2.0 * kPi));
  out.bodyVelocity = R.transpose() * s.linearVelocity;
  out.heaveForce = hull.lastLoads().pressure.force.z();
  out.state = toString(hull.capsize().state());
  out.loads =
      sumLoadColumns(hull.hydrodynamics().loadModels(), hull.lastLoads().loads, hull.lastLoads().radiation);
  return out;
}

} // namespace hullwave::scenario
