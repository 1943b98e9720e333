#include "demos/scenario/ScenarioRun.h"

#include "demos/scenario/ScenarioLoads.h"
#include "hydro/core/Diagnostics.h"
#include "hydro/core/Error.h"
#include "hydro/forces/CalmWaterResistance.h"
#include "hydro/forces/HeadTransverseDecomposition.h"
#include "hydro/forces/RadiationEstimate.h"
#include "hydro/forces/SpeedController.h"
#include "hydro/hull/HullImport.h"
#include "hydro/hydrostatics/FloatingEquilibrium.h"
#include "plugin/BulletConversions.h"
#include "plugin/DynamicsWorld.h"
#include "plugin/HullRigidBody.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>

namespace hullwave::scenario {
namespace {

const char* const kDofNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

/// Running mean and variance (Welford 1962), and the maximum.
struct Accumulator {
  std::size_t n = 0;
  double mean = 0, m2 = 0, max = -std::numeric_limits<double>::infinity();
  void add(double x) {
    ++n;
    const double d = x - mean;
    mean += d / double(n);
    m2 += d * (x - mean);
    max = std::max(max, x);
  }
  MotionStatistics statistics() const {
    MotionStatistics s;
    s.max = n ? max : 0;
    s.mean = mean;
    s.std = n > 1 ? std::sqrt(m2 / double(n - 1)) : 0.0;
    s.significant = 2.0 * s.std;
    return s;
  }
};

TriangleMesh loadHullMesh(const HullSpec& h) {
  ImportOptions o;
  o.scale = h.scale;
  o.up = h.up == "y" ? UpAxis::Y : UpAxis::Z;
  if (h.freeboard) o.freeboard = *h.freeboard;
  return importHull(h.mesh, o);
}

/// Linear drag of the DOFs without restoring (surge, sway, yaw): B_ii += rate (M_ii + A_ii).
void addHorizontalDecay(const RadiationSpec& spec, const Matrix6d& rigidMass, RadiationCoefficients& r) {
  const int dofs[3] = {0, 1, 5};
  for (int k = 0; k < 3; ++k) {
    const int i = dofs[k];
    r.damping(i, i) += spec.horizontalDecayRate[k] * (rigidMass(i, i) + r.addedMass(i, i));
  }
}

/// Radiation coefficients from the scenario's fractions: A_ii = f_i M_ii, and B_ii the fraction
/// of critical damping 2 zeta sqrt(C_ii (M_ii + A_ii)) with the hydrostatic restoring at rest.
RadiationCoefficients radiationFromFractions(const RadiationSpec& spec, const MassProperties& mp,
                                             const FloatingEquilibrium& eq, double rho, double g) {
  Matrix6d M = Matrix6d::Zero();
  M.topLeftCorner<3, 3>() = mp.mass * Eigen::Matrix3d::Identity();
  M.bottomRightCorner<3, 3>() = mp.inertia;
  RadiationCoefficients r;
  for (int i = 0; i < 6; ++i) r.addedMass(i, i) = spec.addedMassFraction[i] * M(i, i);
  Matrix6d C = Matrix6d::Zero();
  const auto& p = eq.properties;
  C(2, 2) = rho * g * p.waterplane.area;
  C(3, 3) = std::max(0.0, rho * g * p.volume * eq.transverseMetacentricHeight);
  C(4, 4) = std::max(0.0, rho * g * p.volume * eq.longitudinalMetacentricHeight);
  Vector6d zeta;
  for (int i = 0; i < 6; ++i) zeta(i) = spec.criticalDamping[i];
  r.damping = dampingFromCriticalFractions(zeta, M, r.addedMass, C);
  addHorizontalDecay(spec, M, r);
  r.rollDampingQuadratic = spec.rollDampingQuadratic * (M(3, 3) + r.addedMass(3, 3));
  return r;
}

/// The scenario's radiation: the strip-theory estimate from the hull (with the scenario's
/// fractions of critical damping), or the plain fractions; plus the horizontal decay rates.
RadiationCoefficients radiationFor(const Scenario& sc, const TriangleMesh& mesh, const MassProperties& mp,
                                   const FloatingEquilibrium& eq, double rho, double g) {
  if (sc.radiation.method == "fractions") return radiationFromFractions(sc.radiation, mp, eq, rho, g);
  RadiationEstimateOptions o;
  o.density = rho, o.gravity = g;
  for (int i = 0; i < 6; ++i) o.criticalFractions(i) = sc.radiation.criticalDamping[i];
  const RadiationEstimate e = estimateRadiation(mesh, mp, eq.pose, o);
  RadiationCoefficients r = e.coefficients;
  addHorizontalDecay(sc.radiation, e.rigidMass, r);
  return r;
}

} // namespace

RunResult runScenario(const Scenario& sc, const std::filesystem::path& out, const Progress& progress) {
  const TriangleMesh mesh = loadHullMesh(sc.hull);
  auto waves = std::make_shared<const WaveField>(makeWaveField(sc.sea, sc.duration));
  const double rho = waves->settings().density, g = waves->settings().gravity;

  HydrostaticSettings hs;
  hs.density = rho, hs.gravity = g;
  HullHydrostatics hydrostatics(mesh, hs);
  const double mass =
      sc.hull.mass ? *sc.hull.mass : rho * hydrostatics.evaluate(hydrostatics.poseAtDraft(*sc.hull.draft)).volume;
  const auto mp = MassProperties::fromRadiiOfGyration(mass, *sc.hull.centreOfGravity, *sc.hull.radiiOfGyration);
  const FloatingEquilibrium eq = solveFloatingEquilibrium(hydrostatics, {mass, mp.centreOfGravity});

  // Turn the hull at rest to its heading about the vertical through the origin.
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(sc.ship.heading, Eigen::Vector3d::UnitZ()));
  Pose start;
  start.rotation = yaw * eq.pose.rotation;
  start.position = yaw * eq.pose.position;
  // Then move it so that its centre of gravity starts above ship.position_m.
  const Eigen::Vector3d G0start = start.toWorld(mp.centreOfGravity);
  start.position += Eigen::Vector3d(sc.ship.position[0] - G0start.x(), sc.ship.position[1] - G0start.y(), 0.0);

  auto body = bullet::createHullRigidBody(mesh, mp, start);
  bullet::DynamicsWorld bulletWorld(waves); // declared after the body, so it is destroyed first
  btDiscreteDynamicsWorld& world = bulletWorld.world;
  bullet::HydroAction& water = bulletWorld.water;
  world.addRigidBody(body.body.get());
  CapsizeSettings capsize;
  capsize.rollThreshold = sc.rollThreshold;
  capsize.heelingAngle = std::min(capsize.heelingAngle, 0.5 * sc.rollThreshold);
  capsize.hysteresis = std::min(capsize.hysteresis, 0.5 * capsize.heelingAngle);
  auto& hull = water.addHull(body.body.get(), mesh, mp, radiationFor(sc, mesh, mp, eq, rho, g), capsize);
  auto& hydro = hull.hydrodynamics();
  if (sc.forceModel != "pressure") {
    // Seed 001's model replaces the pressure integration, with its own radiation at the peak
    // frequency of the sea (or the regular wave's).
    DecompositionSettings ds;
    ds.variant = sc.forceModel == "seed001-literal" ? DecompositionVariant::Seed : DecompositionVariant::Physical;
    ds.density = rho, ds.gravity = g;
    auto model =
        std::make_shared<const HeadTransverseDecomposition>(decompositionHull(mesh, mp, eq.pose, 40, rho, g), ds);
    const double omegaRef = sc.sea.tp > 0 ? 2 * kPi / sc.sea.tp : 0.5;
    hydro.setPressureIntegration(false);
    // Its radiation is at the peak frequency; the scenario's horizontal decay (the low-frequency
    // viscous drag of surge, sway and yaw) is added as for the other models, except in surge under
    // way, where the calm-water resistance below is the surge drag.
    RadiationCoefficients r = model->radiationCoefficients(omegaRef);
    Matrix6d M = Matrix6d::Zero();
    M.topLeftCorner<3, 3>() = mp.mass * Eigen::Matrix3d::Identity();
    M.bottomRightCorner<3, 3>() = mp.inertia;
    RadiationSpec decay = sc.radiation;
    if (sc.ship.speed > 0) decay.horizontalDecayRate[0] = 0.0;
    addHorizontalDecay(decay, M, r);
    hydro.setRadiation(r);
    hydro.addLoad(std::make_shared<HeadTransverseDecompositionLoad>(model, waves));
  }
  if (sc.ship.speed > 0) {
    // Calm-water resistance (ITTC 1957 with a form factor) and a thrust controller holding the speed.
    const auto& p = eq.properties;
    CalmWaterResistanceSettings rs;
    rs.wettedSurface = p.wettedSurface, rs.waterlineLength = p.waterlineLength, rs.density = rho;
    auto resistance = std::make_shared<CalmWaterResistance>(rs);
    auto gains = speedControllerGains(mp.mass + hydro.radiation().addedMass(0, 0), 0.2);
    gains.targetSpeed = sc.ship.speed;
    gains.maximumThrust = 3.0 * resistance->resistance(sc.ship.speed) + 1.0;
    gains.minimumThrust = -gains.maximumThrust;
    hydro.addLoad(resistance);
    hydro.addLoad(std::make_shared<SpeedController>(gains, resistance));
  }
  ScenarioLoads environment(sc, hydro, mesh, eq.pose, start, waves);
  water.setWaveRamp(sc.waveRamp);
  body.body->setLinearVelocity(bullet::toBullet(yaw * Eigen::Vector3d(sc.ship.speed, 0, 0)));

  std::filesystem::create_directories(out);
  std::ofstream csv(out / "timeseries.csv");
  if (!csv) throw Error((out / "timeseries.csv").string() + ": cannot write");
  csv << "t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg,heave_m,u_m_s,v_m_s,w_m_s,heave_force_N,state";
  for (const char* group : ScenarioLoads::kGroupNames)
    csv << ',' << group << "_x_N," << group << "_y_N," << group << "_n_Nm";
  csv << '\n';
  csv << std::setprecision(9);

  const Eigen::Vector3d G0 = start.toWorld(mp.centreOfGravity);
  std::array<Accumulator, 6> acc;
  std::array<std::array<Accumulator, 3>, ScenarioLoads::kGroups> loadAcc;
  RunResult result;
  double statisticsFrom = sc.statisticsFrom;
  if (statisticsFrom >= sc.duration) {
    warn(sc.file.string() + ": statistics_from_s " + std::to_string(sc.statisticsFrom) +
         " s is not before the end of the run: the statistics use the whole run");
    statisticsFrom = 0.0;
  }
  double nextRow = 0.0, nextProgress = 0.0;
  auto record = [&] {
    const auto s = hull.state(water.coordinateSystem(), water.time());
    const Eigen::Vector3d G = s.centreOfGravityWorld();
    const Eigen::Matrix3d R = s.pose.rotation.toRotationMatrix();
    const double roll = radToDeg(CapsizeDetector::heelAngle(s.pose.rotation));
    const double pitch = radToDeg(CapsizeDetector::pitchAngle(s.pose.rotation));
    const double yawDeg = radToDeg(std::atan2(R(1, 0), R(0, 0)));
    // Surge and sway in the axes of the initial heading, heave relative to rest.
    const Eigen::Vector3d d = yaw.conjugate() * (G - G0);
    // Yaw in the summary: the heading change from the start, wrapped to (-180, 180].
    const double yawChange = radToDeg(std::remainder(std::atan2(R(1, 0), R(0, 0)) - sc.ship.heading, 2.0 * kPi));
    const double values[6] = {d.x(), d.y(), d.z(), roll, pitch, yawChange};
    std::array<Eigen::Vector3d, ScenarioLoads::kGroups> groups;
    groups.fill(Eigen::Vector3d::Zero());
    const auto& models = hydro.loadModels();
    const auto& loads = hull.lastLoads().loads;
    for (std::size_t i = 0; i < models.size() && i < loads.size(); ++i)
      if (const int k = ScenarioLoads::group(models[i]->name()); k >= 0)
        groups[k] += Eigen::Vector3d(loads[i].force.x(), loads[i].force.y(), loads[i].moment.z());
    if (water.time() >= statisticsFrom - 1e-9) {
      for (int i = 0; i < 6; ++i) acc[i].add(values[i]);
      for (int k = 0; k < ScenarioLoads::kGroups; ++k)
        for (int j = 0; j < 3; ++j) loadAcc[k][j].add(groups[k](j));
    }
    const Eigen::Vector3d v = R.transpose() * s.linearVelocity;
    csv << water.time() << ',' << G.x() << ',' << G.y() << ',' << G.z() << ',' << roll << ',' << pitch << ','
        << yawDeg << ',' << d.z() << ',' << v.x() << ',' << v.y() << ',' << v.z() << ','
        << hull.lastLoads().pressure.force.z() << ',' << toString(hull.capsize().state());
    for (const auto& gr : groups) csv << ',' << gr.x() << ',' << gr.y() << ',' << gr.z();
    csv << '\n';
    ++result.rows;
  };
  record();
  nextRow = sc.outputInterval;
  while (water.time() < sc.duration - 1e-9) {
    environment.update(water.time());
    water.stepWorld(world, std::min(sc.timeStep, sc.duration - water.time()), sc.timeStep);
    if (water.time() >= nextRow - 1e-9) {
      record();
      nextRow += sc.outputInterval;
    }
    if (progress && water.time() >= nextProgress) {
      progress(water.time() / sc.duration);
      nextProgress += sc.duration / 100.0;
    }
  }
  if (progress) progress(1.0);

  for (int i = 0; i < 6; ++i) result.motions[i] = acc[i].statistics();
  result.capsized = hull.capsize().capsized();
  result.events = hull.capsize().events();
  result.simulatedTime = water.time();
  if (const auto* w = environment.watchEvents()) result.watchEvents = *w;
  for (int k = 0; k < ScenarioLoads::kGroups; ++k)
    for (int j = 0; j < 3; ++j) result.loads[k][j] = loadAcc[k][j].statistics();

  nlohmann::json j;
  j["scenario"] = sc.name;
  j["hull"] = sc.hull.mesh.filename().string();
  j["simulated_time_s"] = result.simulatedTime;
  j["equilibrium"] = {{"draft_m", eq.draft},
                      {"heel_deg", radToDeg(eq.heel)},
                      {"trim_deg", radToDeg(eq.trim)},
                      {"GMt_m", eq.transverseMetacentricHeight}};
  for (int i = 0; i < 6; ++i) {
    const auto& m = result.motions[i];
    j[kDofNames[i]] = {{"max", m.max},
                       {"mean", m.mean},
                       {"std", m.std},
                       {"significant", m.significant},
                       {"unit", i < 3 ? "m" : "deg"}};
  }
  j["statistics_from_s"] = statisticsFrom;
  j["loads"] = nlohmann::json::object();
  const char* const axes[3] = {"x_N", "y_N", "n_Nm"};
  for (int k = 0; k < ScenarioLoads::kGroups; ++k)
    for (int a = 0; a < 3; ++a) {
      const auto& m = result.loads[k][a];
      j["loads"][ScenarioLoads::kGroupNames[k]][axes[a]] = {{"max", m.max}, {"mean", m.mean}, {"std", m.std}};
    }
  j["capsized"] = result.capsized;
  j["events"] = nlohmann::json::array();
  for (const auto& e : result.events)
    j["events"].push_back({{"time_s", e.time},
                           {"heel_deg", radToDeg(e.heel)},
                           {"pitch_deg", radToDeg(e.pitch)},
                           {"cause", toString(e.cause)},
                           {"from", toString(e.from)},
                           {"to", toString(e.to)}});
  // The DP watch circle's events, in the same list (cause drift-off or returned).
  for (const auto& e : result.watchEvents) {
    const bool off = e.kind == WatchCircleEventKind::DriftOff;
    j["events"].push_back({{"time_s", e.time},
                           {"cause", off ? "drift-off" : "returned"},
                           {"from", off ? "inside" : "outside"},
                           {"to", off ? "outside" : "inside"},
                           {"distance_m", e.distance},
                           {"x_m", e.x},
                           {"y_m", e.y}});
  }
  std::ofstream(out / "summary.json") << j.dump(2) << '\n';
  return result;
}

} // namespace hullwave::scenario
