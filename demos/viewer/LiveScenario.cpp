#include "demos/viewer/LiveScenario.h"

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

#include <algorithm>

namespace hullwave::viewer {
namespace {

// The viewer runs open-ended: the sea is discretised for an hour (makeWaveField's record length).
constexpr double kSeaRecordLength = 3600.0;

TriangleMesh loadHullMesh(const scenario::HullSpec& h) {
  ImportOptions o;
  o.scale = h.scale;
  o.up = h.up == "y" ? UpAxis::Y : UpAxis::Z;
  if (h.freeboard) o.freeboard = *h.freeboard;
  return importHull(h.mesh, o);
}

/// B_ii += rate (M_ii + A_ii) for surge, sway and yaw, as the scenario runner does.
void addHorizontalDecay(const scenario::RadiationSpec& spec, const Matrix6d& rigidMass, RadiationCoefficients& r) {
  const int dofs[3] = {0, 1, 5};
  for (int k = 0; k < 3; ++k)
    r.damping(dofs[k], dofs[k]) +=
        spec.horizontalDecayRate[k] * (rigidMass(dofs[k], dofs[k]) + r.addedMass(dofs[k], dofs[k]));
}

/// The scenario's radiation: fractions of the dry mass and of critical damping, or the strip-wise
/// Lewis-form estimate (docs/scenario-format.md, "radiation").
RadiationCoefficients radiationFor(const scenario::Scenario& sc, const TriangleMesh& mesh,
                                   const MassProperties& mp, const FloatingEquilibrium& eq, double rho, double g) {
  Matrix6d M = Matrix6d::Zero();
  M.topLeftCorner<3, 3>() = mp.mass * Eigen::Matrix3d::Identity();
  M.bottomRightCorner<3, 3>() = mp.inertia;
  if (sc.radiation.method == "fractions") {
    RadiationCoefficients r;
    for (int i = 0; i < 6; ++i) r.addedMass(i, i) = sc.radiation.addedMassFraction[i] * M(i, i);
    Matrix6d C = Matrix6d::Zero();
    const auto& p = eq.properties;
    C(2, 2) = rho * g * p.waterplane.area;
    C(3, 3) = std::max(0.0, rho * g * p.volume * eq.transverseMetacentricHeight);
    C(4, 4) = std::max(0.0, rho * g * p.volume * eq.longitudinalMetacentricHeight);
    Vector6d zeta;
    for (int i = 0; i < 6; ++i) zeta(i) = sc.radiation.criticalDamping[i];
    r.damping = dampingFromCriticalFractions(zeta, M, r.addedMass, C);
    addHorizontalDecay(sc.radiation, M, r);
    r.rollDampingQuadratic = sc.radiation.rollDampingQuadratic * (M(3, 3) + r.addedMass(3, 3));
    return r;
  }
  RadiationEstimateOptions o;
  o.density = rho, o.gravity = g;
  for (int i = 0; i < 6; ++i) o.criticalFractions(i) = sc.radiation.criticalDamping[i];
  const RadiationEstimate e = estimateRadiation(mesh, mp, eq.pose, o);
  RadiationCoefficients r = e.coefficients;
  addHorizontalDecay(sc.radiation, e.rigidMass, r);
  return r;
}

} // namespace

LiveScenario::LiveScenario(const scenario::Scenario& sc) : scenario_(sc), mesh_(loadHullMesh(sc.hull)) {
  waves_ = std::make_shared<const WaveField>(makeWaveField(sc.sea, kSeaRecordLength));
  const double rho = waves_->settings().density, g = waves_->settings().gravity;
  HydrostaticSettings hs;
  hs.density = rho, hs.gravity = g;
  HullHydrostatics hydrostatics(mesh_, hs);
  const double mass =
      sc.hull.mass ? *sc.hull.mass : rho * hydrostatics.evaluate(hydrostatics.poseAtDraft(*sc.hull.draft)).volume;
  const auto mp = MassProperties::fromRadiiOfGyration(mass, *sc.hull.centreOfGravity, *sc.hull.radiiOfGyration);
  const FloatingEquilibrium eq = solveFloatingEquilibrium(hydrostatics, {mass, mp.centreOfGravity});

  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(sc.ship.heading, Eigen::Vector3d::UnitZ()));
  Pose start;
  start.rotation = yaw * eq.pose.rotation;
  start.position = yaw * eq.pose.position;
  restHeight_ = start.toWorld(mp.centreOfGravity).z();

  body_ = std::make_unique<bullet::HullRigidBody>(bullet::createHullRigidBody(mesh_, mp, start));
  world_ = std::make_unique<bullet::DynamicsWorld>(waves_);
  world_->world.addRigidBody(body_->body.get());
  CapsizeSettings capsize;
  capsize.rollThreshold = sc.rollThreshold;
  capsize.heelingAngle = std::min(capsize.heelingAngle, 0.5 * sc.rollThreshold);
  capsize.hysteresis = std::min(capsize.hysteresis, 0.5 * capsize.heelingAngle);
  auto& water = world_->water;
  hull_ = &water.addHull(body_->body.get(), mesh_, mp, radiationFor(sc, mesh_, mp, eq, rho, g), capsize);
  auto& hydro = hull_->hydrodynamics();
  if (sc.forceModel != "pressure") {
    DecompositionSettings ds;
    ds.variant = sc.forceModel == "seed001-literal" ? DecompositionVariant::Seed : DecompositionVariant::Physical;
    ds.density = rho, ds.gravity = g;
    auto model =
        std::make_shared<const HeadTransverseDecomposition>(decompositionHull(mesh_, mp, eq.pose, 40, rho, g), ds);
    const double omegaRef = sc.sea.tp > 0 ? 2 * kPi / sc.sea.tp : 0.5;
    hydro.setPressureIntegration(false);
    hydro.setRadiation(model->radiationCoefficients(omegaRef));
    hydro.addLoad(std::make_shared<HeadTransverseDecompositionLoad>(model, waves_));
  }
  if (sc.ship.speed > 0) {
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
  water.setWaveRamp(sc.waveRamp);
  body_->body->setLinearVelocity(bullet::toBullet(yaw * Eigen::Vector3d(sc.ship.speed, 0, 0)));
}

LiveScenario::~LiveScenario() = default;

void LiveScenario::advance(double dt) {
  require(dt > 0 && dt < 1.0, "LiveScenario::advance: the frame step must be in (0, 1) s");
  world_->water.stepWorld(world_->world, dt, scenario_.timeStep);
}

double LiveScenario::time() const {
  return world_->water.time();
}

double LiveScenario::waveRampFactor() const {
  return hull_->hydrodynamics().pressureModel().rampFactor(time());
}

RigidBodyState LiveScenario::hullState() const {
  return hull_->state(world_->water.coordinateSystem(), time());
}

const HullHydrodynamics& LiveScenario::hydrodynamics() const {
  return hull_->hydrodynamics();
}

const CapsizeDetector& LiveScenario::capsize() const {
  return hull_->capsize();
}

double LiveScenario::weight() const {
  return hull_->hydrodynamics().massProperties().mass * waves_->settings().gravity;
}

Motion LiveScenario::motion() const {
  const RigidBodyState s = hullState();
  return {time(), radToDeg(CapsizeDetector::heelAngle(s.pose.rotation)),
          radToDeg(CapsizeDetector::pitchAngle(s.pose.rotation)), s.centreOfGravityWorld().z() - restHeight_};
}

} // namespace hullwave::viewer
