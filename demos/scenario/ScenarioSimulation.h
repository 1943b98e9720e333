#pragma once
// A scenario set up and ready to step: the hull at its calm-water equilibrium, turned to its
// heading and placed at ship.position_m, in the scenario's sea, with its radiation, force model,
// speed controller, environment and DP loads, inside a Bullet world with the HydroAction.
// `hullwave run` (ScenarioRun.h) steps it to the end and writes the outputs; the viewer steps it a
// frame at a time. One set-up for both, so that what is drawn is what is run.
#include "demos/scenario/Scenario.h"
#include "hydro/hydrostatics/FloatingEquilibrium.h"

#include <Eigen/Geometry>
#include <memory>

namespace hullwave::bullet {
struct DynamicsWorld;
struct HullRigidBody;
class FloatingHull;
class HydroAction;
} // namespace hullwave::bullet

namespace hullwave::scenario {

class ScenarioLoads;

class ScenarioSimulation {
public:
  /// Builds the run; the sea is discretised for `seaRecordLength` seconds (makeWaveField's record
  /// length: the run's duration, or longer for an open-ended viewer). Throws Error for a scenario
  /// that cannot run (a hull that sinks, bad mass properties, ...).
  ScenarioSimulation(const Scenario& scenario, double seaRecordLength);
  ~ScenarioSimulation();
  ScenarioSimulation(const ScenarioSimulation&) = delete;
  ScenarioSimulation& operator=(const ScenarioSimulation&) = delete;

  /// Applies the set-point changes due now, then steps the world by dt (sub-stepped at the
  /// scenario's time step).
  void advance(double dt);
  double time() const;

  const Scenario& scenario() const { return scenario_; }
  const TriangleMesh& mesh() const { return mesh_; }
  const std::shared_ptr<const WaveField>& waves() const { return waves_; }
  const MassProperties& massProperties() const { return mass_; }
  /// The upright equilibrium at heading 0, and the start pose (turned and placed).
  const FloatingEquilibrium& equilibrium() const { return equilibrium_; }
  const Pose& start() const { return start_; }
  /// The rotation by the scenario's heading about the vertical.
  const Eigen::Quaterniond& heading() const { return heading_; }

  bullet::HydroAction& water();
  const bullet::HydroAction& water() const;
  bullet::FloatingHull& hull() { return *hull_; }
  const bullet::FloatingHull& hull() const { return *hull_; }
  const ScenarioLoads& environment() const { return *environment_; }

private:
  Scenario scenario_;
  TriangleMesh mesh_;
  std::shared_ptr<const WaveField> waves_;
  MassProperties mass_;
  FloatingEquilibrium equilibrium_;
  Pose start_;
  Eigen::Quaterniond heading_ = Eigen::Quaterniond::Identity();
  std::unique_ptr<bullet::HullRigidBody> body_;
  std::unique_ptr<bullet::DynamicsWorld> world_; // after the body: destroyed first
  bullet::FloatingHull* hull_ = nullptr;
  std::unique_ptr<ScenarioLoads> environment_;
};

} // namespace hullwave::scenario
