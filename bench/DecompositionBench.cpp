// SPDX-License-Identifier: MIT
// The head/transverse decomposition load alone (issue 18): HeadTransverseDecompositionLoad::compute
// for the 70 m vessel of HullStep (same mesh, mass and sea: short-crested JONSWAP, Hs 2.5 m, Tp 8 s,
// ITTC spreading), at 2 m/s ahead, heading changing a little every step (the velocity turns with
// the hull: a velocity fixed in the world while the hull turned made the forward speed sweep
// +-2 m/s and rebuild the table every half turn, which the step's time then mostly measured).
// DecompositionStep/<components>: tabulated (the default; the table is built before timing, its
// build is DecompositionTableBuild). DecompositionStepSeed: the literal variant, tabulated.
// DecompositionStepDirect: the direct strip integration every step (the reference).
// Counter ns_per_component: the per-component cost of one step.
#include "hydro/forces/DecompositionTransferTable.h"
#include "hydro/hydrostatics/HullHydrostatics.h"
#include "hydro/waves/SeaState.h"
#include "meshes/generators/ShipHulls.h"

#include <benchmark/benchmark.h>

namespace {
using namespace hullwave;

struct Setup {
  std::shared_ptr<const HeadTransverseDecomposition> model;
  std::shared_ptr<const WaveField> waves;
  RigidBodyState state;
};

Setup setup(int components, DecompositionVariant variant) {
  const TriangleMesh mesh = meshgen::vessel70m(50, 22); // HullStep/5000's mesh
  HullHydrostatics hydrostatics(mesh);
  const Pose pose = hydrostatics.poseAtDraft(6.6);
  const double mass = 1025.0 * hydrostatics.evaluate(pose).volume;
  const auto mp = MassProperties::fromRadiiOfGyration(mass, {0, 0, 5.5}, {6, 17.5, 17.5});
  SeaState sea;
  sea.spectrum = "jonswap", sea.hs = 2.5, sea.tp = 8.0, sea.direction = 2.0, sea.spreading = "ittc";
  sea.components = components;
  DecompositionSettings ds;
  ds.variant = variant;
  Setup s;
  s.model = std::make_shared<const HeadTransverseDecomposition>(decompositionHull(mesh, mp, pose, 40), ds);
  s.waves = std::make_shared<const WaveField>(makeWaveField(sea));
  s.state.pose = pose;
  s.state.centreOfGravity = mp.centreOfGravity;
  s.state.linearVelocity = {2.0, 0.0, 0.0};
  return s;
}

void step(benchmark::State& state, DecompositionVariant variant, DecompositionEvaluation evaluation) {
  const int components = int(state.range(0));
  Setup s = setup(components, variant);
  HeadTransverseDecompositionLoad load(s.model, s.waves);
  load.setEvaluation(evaluation);
  load.compute(s.state, 0.01); // builds the table
  const Eigen::Quaterniond rest = s.state.pose.rotation;
  double t = 0.0;
  for (auto _ : state) {
    s.state.time = (t += 0.01);
    s.state.pose.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * t, Eigen::Vector3d::UnitZ())) * rest;
    s.state.linearVelocity = s.state.pose.rotation * Eigen::Vector3d(2.0, 0.0, 0.0);
    benchmark::DoNotOptimize(load.compute(s.state, 0.01).force.z());
  }
  state.counters["ns_per_component"] = benchmark::Counter(
      components * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void DecompositionStep(benchmark::State& state) {
  step(state, DecompositionVariant::Physical, DecompositionEvaluation::Tabulated);
}
void DecompositionStepSeed(benchmark::State& state) {
  step(state, DecompositionVariant::Seed, DecompositionEvaluation::Tabulated);
}
void DecompositionStepDirect(benchmark::State& state) {
  step(state, DecompositionVariant::Physical, DecompositionEvaluation::Direct);
}

// Building the table once (per sea and hull, and when the speed leaves its +-2 m/s range).
void DecompositionTableBuild(benchmark::State& state) {
  const Setup s = setup(int(state.range(0)), DecompositionVariant::Physical);
  std::size_t values = 0;
  for (auto _ : state) {
    const DecompositionTransferTable table(*s.model, *s.waves, 2.0);
    values = table.valueCount();
    benchmark::DoNotOptimize(values);
  }
  state.counters["table_MB"] = double(values) * 8e-6; // single-precision complex values
}

BENCHMARK(DecompositionStep)->Arg(32)->Arg(128)->Arg(512)->Unit(benchmark::kMicrosecond);
BENCHMARK(DecompositionStepSeed)->Arg(128)->Unit(benchmark::kMicrosecond);
BENCHMARK(DecompositionStepDirect)->Arg(128)->Unit(benchmark::kMicrosecond);
BENCHMARK(DecompositionTableBuild)->Arg(128)->Unit(benchmark::kMillisecond);

} // namespace
