// One full hull-step of the plug-in's hydrodynamics (issue 4): vertices to the world, the wave
// field at the vertices, clipping, the pressure at the wetted corners, pressure integration,
// radiation and the implicit added-mass solve; engine-free (HullHydrodynamics::compute), which is
// all the Bullet binding adds to a Bullet step besides two impulses.
// Cases HullStep/<triangles>/<components>: the seed 001 vessel (70 m) at about 1k, 5k and 20k
// triangles, in calm water (0) or a short-crested JONSWAP sea (Hs 2.5 m, Tp 8 s, ITTC spreading).
// Counters: ns per triangle, and ns per vertex x component (the wave kernel's share dominates).
// HullStepDoubleWaves: the same with the double wave kernel.
#include "hydro/forces/HullHydrodynamics.h"
#include "hydro/hydrostatics/FloatingEquilibrium.h"
#include "hydro/waves/SeaState.h"
#include "meshes/generators/ShipHulls.h"

#include <benchmark/benchmark.h>

namespace {
using namespace hullwave;

TriangleMesh vesselWithTriangles(int triangles) {
  // vessel70m(stations, waterlines) has about 4 stations x (waterlines + 2) triangles.
  switch (triangles) {
  case 1000:
    return meshgen::vessel70m(25, 8);
  case 5000:
    return meshgen::vessel70m(50, 22);
  default:
    return meshgen::vessel70m(100, 48);
  }
}

void hullStep(benchmark::State& state, Arithmetic arithmetic) {
  const TriangleMesh mesh = vesselWithTriangles(int(state.range(0)));
  const int components = int(state.range(1));
  SeaState sea;
  if (components > 0) {
    sea.spectrum = "jonswap", sea.hs = 2.5, sea.tp = 8.0, sea.direction = 2.0, sea.spreading = "ittc";
    sea.components = components;
  }
  if (components == 1) sea.spectrum = "regular";
  auto waves = std::make_shared<const WaveField>(makeWaveField(sea));
  HullHydrostatics hydrostatics(mesh);
  const double mass = 1025.0 * hydrostatics.evaluate(hydrostatics.poseAtDraft(6.6)).volume;
  const auto mp = MassProperties::fromRadiiOfGyration(mass, {0, 0, 5.5}, {6, 17.5, 17.5});
  HullHydrodynamics hydro(mesh, mp, waves);
  hydro.pressureModel().setWaveArithmetic(arithmetic);
  RigidBodyState s;
  s.pose = hydrostatics.poseAtDraft(6.6);
  s.centreOfGravity = mp.centreOfGravity;
  double t = 0;
  for (auto _ : state) {
    s.time = (t += 0.01);
    benchmark::DoNotOptimize(hydro.compute(s, {0, 0, -9.80665}, 0.01).engineForce.force.z());
  }
  // The wave kernel runs once per vertex and component (wetted corners take their vertex's value).
  const double points = double(mesh.vertices.size());
  state.counters["triangles"] = double(mesh.triangleCount());
  state.counters["ns_per_triangle"] =
      benchmark::Counter(double(mesh.triangleCount()) * 1e-9,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  if (components > 1)
    state.counters["ns_per_point_component"] = benchmark::Counter(
        points * components * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// The default: the wave kernel in float, positions relative to the hull (FroudeKrylovForce.h).
void HullStep(benchmark::State& state) {
  hullStep(state, Arithmetic::Float);
}
/// The same with the double wave kernel (cos/exp to ~1e-15), for comparison.
void HullStepDoubleWaves(benchmark::State& state) {
  hullStep(state, Arithmetic::Double);
}

BENCHMARK(HullStep)->ArgsProduct({{1000, 5000, 20000}, {0, 1, 32, 128}})->Unit(benchmark::kMicrosecond);
BENCHMARK(HullStepDoubleWaves)->ArgsProduct({{5000}, {32, 128}})->Unit(benchmark::kMicrosecond);

} // namespace
