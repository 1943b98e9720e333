// SPDX-License-Identifier: MIT
// The plug-in's real path (issue 12): btDiscreteDynamicsWorld::stepSimulation with the HydroAction
// and N hulls, everything a game pays per frame (Bullet's own sub-step, the state read, the hull
// loads, the impulses, the capsize detector), to compare with HullStep (HullStepBench.cpp), which
// times HullHydrodynamics::compute alone.
//
// WorldStep/<hulls>/<triangles>/<components>: the 70 m vessel of HullStep (same meshes, mass, sea:
// calm water for 0 components, else the short-crested JONSWAP Hs 2.5 m, Tp 8 s), released at its
// 6.6 m draft, hulls 200 m apart on a grid (no contacts). Each iteration is one
// stepSimulation(1/60, 1, 1/60): exactly one internal sub-step (counter substeps_per_step), so one
// iteration is one HullStep per hull plus Bullet. Heave, roll and pitch have 10, 5 and 10 % of
// critical damping so the hulls stay near their draft over the run (the same arithmetic per step as
// zero damping: the 6x6 solve is done either way).
// WorldStepThreads/<hulls>/<triangles>/<components>/<threads>: the same with
// HydroAction::setThreadCount(threads); the CPU column is the whole process's.
// WorldStepAdvised/<hulls>/<triangles>/<components>: HydroAction::stepWorld(1/60), the C API's
// hw_world_step: the same plus the time-step advice (one pass over each hull's vertices).
// WorldStepDecomposition/<hulls>/<triangles>/<components>: the same world with every hull in the
// head/transverse decomposition (ForceModelSwitch, as hw_hull_set_force_model: 40 strips, its
// radiation at the sea's peak frequency; one model shared by the identical hulls, which start at
// rest and so share one table (DecompositionTableCache), built by a step before the timing), the
// distant ships of issue 18.
// Counter us_per_hull: the iteration time divided by the number of hulls. WorldStep is timed like
// HullStep (CPU time of the benchmark's thread decides the iteration count); WorldStepThreads uses
// wall-clock time, the figure that matters when other threads work.
#include "hydro/core/Constants.h"
#include "hydro/forces/ForceModelSwitch.h"
#include "hydro/hydrostatics/HullHydrostatics.h"
#include "hydro/waves/SeaState.h"
#include "meshes/generators/ShipHulls.h"
#include "plugin/DynamicsWorld.h"
#include "plugin/HullRigidBody.h"

#include <benchmark/benchmark.h>
#include <cmath>

namespace {
using namespace hullwave;

TriangleMesh vesselWithTriangles(int triangles) {
  // The same meshes as HullStep: vessel70m(stations, waterlines) has about 4 stations x
  // (waterlines + 2) triangles.
  switch (triangles) {
  case 1000:
    return meshgen::vessel70m(25, 8);
  case 5000:
    return meshgen::vessel70m(50, 22);
  default:
    return meshgen::vessel70m(100, 48);
  }
}

WaveField seaWithComponents(int components) {
  SeaState sea;
  if (components > 0) {
    sea.spectrum = "jonswap", sea.hs = 2.5, sea.tp = 8.0, sea.direction = 2.0, sea.spreading = "ittc";
    sea.components = components;
  }
  if (components == 1) sea.spectrum = "regular";
  return makeWaveField(sea);
}

struct World {
  // Bodies first: they outlive the world that refers to them.
  std::vector<bullet::HullRigidBody> bodies;
  bullet::DynamicsWorld dynamics;

  std::vector<std::unique_ptr<ForceModelSwitch>> switches;

  World(int hulls, int triangles, int components, bool decomposition = false)
      : dynamics(std::make_shared<const WaveField>(seaWithComponents(components))) {
    const TriangleMesh mesh = vesselWithTriangles(triangles);
    HullHydrostatics hydrostatics(mesh);
    const Pose atDraft = hydrostatics.poseAtDraft(6.6);
    const double kg = 5.5;
    const HydrostaticProperties p = hydrostatics.evaluate(atDraft, kg);
    const double mass = p.displacement;
    const auto mp = MassProperties::fromRadiiOfGyration(mass, {0, 0, kg}, {6, 17.5, 17.5});
    // B_ii = 2 zeta sqrt(C_ii M_ii) with C33 = rho g Aw, C44 = rho g V GMt, C55 = rho g V GMl.
    const double rhoG = p.density * p.gravity;
    RadiationCoefficients radiation;
    radiation.damping(2, 2) = 2 * 0.10 * std::sqrt(rhoG * p.waterplane.area * mass);
    radiation.damping(3, 3) = 2 * 0.05 * std::sqrt(rhoG * p.volume * *p.GMt * mp.inertia(0, 0));
    radiation.damping(4, 4) = 2 * 0.10 * std::sqrt(rhoG * p.volume * *p.GMl * mp.inertia(1, 1));
    bodies.reserve(std::size_t(hulls));
    for (int i = 0; i < hulls; ++i) {
      Pose pose = atDraft;
      pose.position += Eigen::Vector3d(200.0 * (i % 10), 200.0 * (i / 10), 0.0);
      bodies.push_back(bullet::createHullRigidBody(mesh, mp, pose));
      dynamics.world.addRigidBody(bodies.back().body.get());
      dynamics.water.addHull(bodies.back().body.get(), mesh, mp, radiation);
    }
    if (decomposition) useDecomposition(mesh, mp, atDraft);
  }

  void useDecomposition(const TriangleMesh& mesh, const MassProperties& mp, const Pose& atDraft) {
    const auto model =
        std::make_shared<const HeadTransverseDecomposition>(decompositionHull(mesh, mp, atDraft, 40));
    const double peakFrequency = 2.0 * kPi / 8.0;
    for (std::size_t i = 0; i < dynamics.water.hullCount(); ++i) {
      auto load = std::make_shared<HeadTransverseDecompositionLoad>(model, dynamics.water.sea().field());
      switches.push_back(std::make_unique<ForceModelSwitch>(dynamics.water.hull(i).hydrodynamics(), load,
                                                            model->radiationCoefficients(peakFrequency)));
      switches.back()->use(ForceModel::Decomposition);
    }
    const btScalar h = btScalar(1.0 / 60.0);
    dynamics.world.stepSimulation(h, 1, h); // builds each hull's table
  }
};

void worldStep(benchmark::State& state, unsigned threads, bool advised = false, bool decomposition = false) {
  const int hulls = int(state.range(0));
  World w(hulls, int(state.range(1)), int(state.range(2)), decomposition);
  w.dynamics.water.setThreadCount(threads);
  const btScalar h = btScalar(1.0 / 60.0);
  long subSteps = 0;
  if (advised)
    for (auto _ : state) subSteps += w.dynamics.water.stepWorld(w.dynamics.world, 1.0 / 60.0);
  else
    for (auto _ : state) subSteps += w.dynamics.world.stepSimulation(h, 1, h);
  state.counters["substeps_per_step"] = double(subSteps) / double(state.iterations());
  state.counters["us_per_hull"] = benchmark::Counter(
      double(hulls) * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  std::size_t faulted = 0;
  for (std::size_t i = 0; i < w.dynamics.water.hullCount(); ++i)
    faulted += w.dynamics.water.hull(i).faultedSteps();
  if (faulted > 0) state.SkipWithError("a hull faulted during the benchmark");
}

void WorldStep(benchmark::State& state) {
  worldStep(state, 1);
}
void WorldStepThreads(benchmark::State& state) {
  worldStep(state, unsigned(state.range(3)));
}
void WorldStepAdvised(benchmark::State& state) {
  worldStep(state, 1, true);
}
void WorldStepDecomposition(benchmark::State& state) {
  worldStep(state, 1, false, true);
}

BENCHMARK(WorldStep)->ArgsProduct({{1}, {1000, 5000, 20000}, {0, 128}})->Unit(benchmark::kMicrosecond);
// 100 hulls: 100 HullSteps per iteration (tens of ms); a few iterations suffice.
BENCHMARK(WorldStep)->Args({100, 5000, 128})->Iterations(20)->Unit(benchmark::kMillisecond);
BENCHMARK(WorldStepThreads)
    ->ArgsProduct({{100}, {5000}, {128}, {1, 2}})
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(WorldStepThreads)
    ->Args({8, 5000, 128, 2})
    ->Unit(benchmark::kMicrosecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
// 100 hulls, one table (0.45 s, 16 MB) built before the timing.
BENCHMARK(WorldStepDecomposition)->Args({100, 5000, 128})->Iterations(200)->Unit(benchmark::kMicrosecond);
BENCHMARK(WorldStepAdvised)->ArgsProduct({{1}, {5000}, {0, 128}})->Unit(benchmark::kMicrosecond);

} // namespace
