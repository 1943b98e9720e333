// SPDX-License-Identifier: MIT
#include "hydro/forces/HullHydrodynamics.h"

#include "hydro/core/Error.h"
#include "hydro/forces/AddedMassCoriolis.h"
#include "hydro/forces/ImplicitAddedMass.h"

#include <sstream>

namespace hullwave {

HullHydrodynamics::HullHydrodynamics(const TriangleMesh& hull, const MassProperties& mass,
                                     std::shared_ptr<const WaveField> waves, RadiationCoefficients radiation)
    : HullHydrodynamics(hull, mass,
                        std::make_shared<const Sea>(
                            waves ? std::move(waves)
                                  : throw Error("HullHydrodynamics: " + hull.source + ": no wave field given")),
                        std::move(radiation)) {}

HullHydrodynamics::HullHydrodynamics(const TriangleMesh& hull, const MassProperties& mass,
                                     std::shared_ptr<const Sea> sea, RadiationCoefficients radiation)
    : mass_(mass),
      sea_(sea ? std::move(sea) : throw Error("HullHydrodynamics: " + hull.source + ": no sea given")),
      seaGeneration_(sea_->generation()), radiation_(std::move(radiation)), pressure_(hull, sea_->field()) {
  mass_.validate(hull.source + ": mass properties");
  radiation_.validate(hull.source + ": radiation coefficients");
  pressure_.setRamp(sea_->ramp());
}

void HullHydrodynamics::setSea(std::shared_ptr<const Sea> sea) {
  require(sea != nullptr, "HullHydrodynamics::setSea: " + pressure_.hull().source + ": no sea given");
  sea_ = std::move(sea);
  seaGeneration_ = 0; // the pressure model takes the new sea's field and ramp at the next compute()
}

void HullHydrodynamics::addLoad(std::shared_ptr<LoadModel> load) {
  require(load != nullptr, "HullHydrodynamics::addLoad: no load model given");
  loadModels_.push_back(std::move(load));
}

void HullHydrodynamics::setRadiation(RadiationCoefficients r) {
  r.validate();
  radiation_ = std::move(r);
}

Eigen::Matrix3d HullHydrodynamics::dampingAxes(const Eigen::Quaterniond& bodyToWorld,
                                               const Eigen::Matrix3d& R) const {
  if (attitude_) return R; // the table's coefficients are in body axes already, heel included
  // Constant coefficients are the upright hull's, stated in the water's axes (the body's turned
  // back about x by the heel, so that their y and z are horizontal and vertical), as the
  // attitude-dependent table keeps its fractions of critical damping (AttitudeDependentRadiation.h).
  // Linear seakeeping states its coefficients in axes that follow the mean position and do not roll
  // with the hull (Fossen 2011, "Handbook of Marine Craft Hydrodynamics and Motion Control", ch. 5,
  // the seakeeping frame).
  // Heave damping then stays vertical at heel instead of turning into a sway force with the body's
  // z axis. The roll rate about x is the same in both axes.
  const double heel = AttitudeDependentRadiation::heelOf(bodyToWorld);
  return R * Eigen::AngleAxisd(heel, Eigen::Vector3d::UnitX()).toRotationMatrix().transpose();
}

const HydroLoads& HullHydrodynamics::compute(const RigidBodyState& state, const Eigen::Vector3d& gravityWorld,
                                             double timeStep) {
  if (!(timeStep > 0.0 && std::isfinite(timeStep))) {
    std::ostringstream s;
    s << "time step " << timeStep << " s must be positive and finite";
    throw Error(s.str());
  }
  if (!(state.pose.position.allFinite() && state.pose.rotation.coeffs().allFinite() &&
        state.linearVelocity.allFinite() && state.angularVelocity.allFinite() && std::isfinite(state.time)))
    throw Error("hull state has NaN or infinite position, attitude or velocity (the simulation has blown up "
                "before the hydrodynamics was asked)");
  const Eigen::Matrix3d R = state.pose.rotation.toRotationMatrix();
  if (sea_->generation() != seaGeneration_) {
    pressure_.setWaves(sea_->field());
    pressure_.setRamp(sea_->ramp());
    seaGeneration_ = sea_->generation();
  }
  const StepContext step{*sea_, timeStep};
  loads_.pressure = pressureOn_ ? pressure_.compute(state) : Wrench{};
  loads_.loads.resize(loadModels_.size());
  for (std::size_t i = 0; i < loadModels_.size(); ++i) loads_.loads[i] = loadModels_[i]->computeInSea(state, step);
  const double rollRate = (R.transpose() * state.angularVelocity).x();
  loads_.immersion = 1.0;
  if (attitude_) {
    if (pressureOn_) loads_.immersion = immersionRatio(loads_.pressure.force, mass_.mass, gravityWorld);
    current_ = attitude_->at(state.pose.rotation, loads_.immersion);
  }
  const RadiationCoefficients& radiation = currentRadiation();
  loads_.addedMass = rotateToWorld(radiation.addedMass, R);
  loads_.damping = rotateToWorld(linearisedDamping(radiation, rollRate), dampingAxes(state.pose.rotation, R));

  const Matrix6d M = rigidBodyMassMatrix(mass_.mass, mass_.inertia, R);
  Wrench weight{mass_.mass * gravityWorld, Eigen::Vector3d::Zero()};
  Wrench applied = weight;
  applied += loads_.pressure;
  for (const auto& l : loads_.loads) applied += l;
  const Vector6d v = state.generalisedVelocity();
  loads_.addedMassCoriolis = coriolis_ ? addedMassCoriolisWrench(radiation.addedMass, state) : Wrench{};
  Wrench explicitTotal = applied;
  explicitTotal += loads_.addedMassCoriolis;
  loads_.acceleration =
      implicitAcceleration(M, loads_.addedMass, loads_.damping, explicitTotal.asVector(), v, timeStep);
  const Vector6d Ma = M * loads_.acceleration;
  // What the radiation contributed: M a = W + F_p + F_loads + F_rad (the Coriolis part is radiation).
  loads_.radiation = Wrench::fromVector(Ma - applied.asVector());
  loads_.engineForce = Wrench::fromVector(Ma);
  if (!loads_.engineForce.allFinite())
    throw Error(pressure_.hull().source + ": the hydrodynamic force is not finite");
  return loads_;
}

} // namespace hullwave
