#pragma once
// A scenario stepped frame by frame for the viewer: the same set-up as `hullwave run`
// (demos/scenario/ScenarioRun.cpp: hull at its calm-water equilibrium turned to its heading, the
// scenario's sea, radiation, force model and speed controller inside a Bullet world with the
// HydroAction), but advanced on demand instead of to the end in one call.
//
// The set-up mirrors runScenario() step for step through the public headers, because
// ScenarioRun.h exposes only the whole run; when the scenario library gains a steppable run, this
// class should become a thin wrapper around it.
#include "demos/scenario/Scenario.h"
#include "hydro/forces/HullHydrodynamics.h"
#include "hydro/stability/CapsizeDetector.h"

#include <memory>

namespace hullwave::bullet {
struct DynamicsWorld;
struct HullRigidBody;
class FloatingHull;
} // namespace hullwave::bullet

namespace hullwave::viewer {

/// Roll and pitch (deg, CapsizeDetector's heel and pitch angles) and heave (m, of the centre of
/// gravity relative to its rest height), as in timeseries.csv.
struct Motion {
  double time = 0, roll = 0, pitch = 0, heave = 0;
};

class LiveScenario {
public:
  /// Builds the run; throws Error for a scenario that cannot run (as runScenario would).
  explicit LiveScenario(const scenario::Scenario& scenario);
  ~LiveScenario();
  LiveScenario(const LiveScenario&) = delete;
  LiveScenario& operator=(const LiveScenario&) = delete;

  /// Steps the Bullet world by `dt` s (sub-stepped at the scenario's time step).
  void advance(double dt);

  double time() const;
  const scenario::Scenario& scenario() const { return scenario_; }
  const TriangleMesh& hullMesh() const { return mesh_; }
  /// The wave field the physics uses, and the start-up ramp factor it applies at time().
  const WaveField& waves() const { return *waves_; }
  double waveRampFactor() const;
  /// The hull's state in the hydro frame, its loads of the last sub-step and its capsize detector.
  RigidBodyState hullState() const;
  const HullHydrodynamics& hydrodynamics() const;
  const CapsizeDetector& capsize() const;
  double weight() const; ///< m g, N: the scale of the force arrows
  Motion motion() const;

private:
  scenario::Scenario scenario_;
  TriangleMesh mesh_;
  std::shared_ptr<const WaveField> waves_;
  std::unique_ptr<bullet::HullRigidBody> body_;
  std::unique_ptr<bullet::DynamicsWorld> world_; // after the body: destroyed first
  bullet::FloatingHull* hull_ = nullptr;
  double restHeight_ = 0.0;
};

} // namespace hullwave::viewer
