// SPDX-License-Identifier: MIT
// The tabulated head/transverse decomposition (DecompositionTransferTable.h) against the direct
// strip integration it replaces (HeadTransverseDecomposition::excitation, the reference), for the
// 70 m vessel of the benchmarks in a short-crested JONSWAP sea.
//
// The contract (issue 18): every DOF of the excitation within 0.5 % of that DOF's amplitude (the
// largest |F_j| of the direct evaluation over the same record). The table's own bound is 1e-3 of
// each component's strip sum (header comment), so the 0.5 % leaves a factor 5 for the heading and
// frequency dependence the bound's K does not model. Not covered: finite depth (the model is
// deep-water), and headings/speeds of other hulls than this one (the node rule scales with the
// hull's length and beam, so a longer hull gets more nodes, but only this hull is checked).
#include "hydro/forces/DecompositionTransferTable.h"

#include "hydro/core/Error.h"
#include "hydro/forces/DecompositionTableCache.h"
#include "hydro/hydrostatics/HullHydrostatics.h"
#include "hydro/waves/SeaState.h"
#include "meshes/generators/ShipHulls.h"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>

using namespace hullwave;

namespace {
struct Vessel {
  TriangleMesh mesh = meshgen::vessel70m(50, 22);
  HullHydrostatics hydrostatics{mesh};
  Pose pose = hydrostatics.poseAtDraft(6.6);
  MassProperties mass = MassProperties::fromRadiiOfGyration(1025.0 * hydrostatics.evaluate(pose).volume,
                                                            {0, 0, 5.5}, {6, 17.5, 17.5});
};

const Vessel& vessel() {
  static const Vessel v;
  return v;
}

std::shared_ptr<const HeadTransverseDecomposition> model(DecompositionVariant variant) {
  DecompositionSettings s;
  s.variant = variant;
  s.rollViscousDamping = 1e7;
  const Vessel& v = vessel();
  return std::make_shared<const HeadTransverseDecomposition>(decompositionHull(v.mesh, v.mass, v.pose, 40), s);
}

std::shared_ptr<const WaveField> sea(double tp, double direction, int components, unsigned seed = 1) {
  SeaState s;
  s.spectrum = "jonswap", s.hs = 2.5, s.tp = tp, s.direction = direction, s.spreading = "ittc";
  s.components = components;
  s.seed = seed;
  return std::make_shared<const WaveField>(makeWaveField(s));
}

// A ship track: position of G, heading and forward speed at time t.
struct Track {
  std::function<Eigen::Vector2d(double)> position;
  std::function<double(double)> heading;
  double speed = 0.0;
};

// The largest error of the table over the record, per DOF, as a fraction of the DOF's amplitude.
Vector6d relativeError(const HeadTransverseDecomposition& m, const WaveField& w, const Track& track,
                       double duration, double dt) {
  const DecompositionTransferTable table(m, w, track.speed);
  Vector6d amplitude = Vector6d::Zero(), error = Vector6d::Zero();
  for (double t = 0.0; t <= duration; t += dt) {
    const Eigen::Vector2d p = track.position(t);
    const double psi = track.heading(t);
    const Vector6d direct = m.excitation(w, p, psi, t, track.speed);
    const Vector6d tabulated = table.excitation(p, psi, t, track.speed);
    amplitude = amplitude.cwiseMax(direct.cwiseAbs());
    error = error.cwiseMax((tabulated - direct).cwiseAbs());
  }
  return error.cwiseQuotient(amplitude);
}

void expectWithinContract(const Vector6d& e, const char* what) {
  for (int j = 0; j < 6; ++j) EXPECT_LT(e(j), 0.005) << what << ", DOF " << j;
}
} // namespace

// Fixed headings that are nowhere near a node on purpose (irrational fractions of the grid), at
// rest and at 5 m/s, for both variants.
TEST(DecompositionTransferTable, MatchesDirectEvaluationBetweenNodes) {
  const auto w = sea(8.0, 2.0, 64);
  for (auto variant : {DecompositionVariant::Physical, DecompositionVariant::Seed}) {
    const auto m = model(variant);
    for (double psi : {0.0123, 0.7071, 1.9999, 3.1416, 4.4721, -2.2360}) {
      for (double U : {0.0, 5.0}) {
        Track track{[](double) { return Eigen::Vector2d(13.0, -7.0); }, [psi](double) { return psi; }, U};
        const Vector6d e = relativeError(*m, *w, track, 30.0, 0.37);
        const std::string what = std::string(variant == DecompositionVariant::Seed ? "seed" : "physical") +
                                 " psi " + std::to_string(psi) + " U " + std::to_string(U);
        expectWithinContract(e, what.c_str());
      }
    }
  }
}

// A steady turn: 3 m/s on a circle of 150 m radius (a full turn in 314 s), so the relative heading
// of every component sweeps through all its grid intervals, with a short sea (Tp 6 s: more nodes).
TEST(DecompositionTransferTable, MatchesDirectEvaluationOverASteadyTurn) {
  const double R = 150.0, U = 3.0, r = U / R;
  Track track{[=](double t) { return Eigen::Vector2d(R * std::sin(r * t), R * (1.0 - std::cos(r * t))); },
              [=](double t) { return r * t; }, U};
  for (double tp : {6.0, 10.0}) {
    const auto w = sea(tp, 0.5, 128, 7);
    for (auto variant : {DecompositionVariant::Physical, DecompositionVariant::Seed}) {
      const Vector6d e = relativeError(*model(variant), *w, track, 2.0 * kPi / r, 0.5);
      expectWithinContract(e, variant == DecompositionVariant::Seed ? "seed turn" : "physical turn");
    }
  }
}

// A heading on a node (beta = 0, following seas, node 0 of every grid) of a one-component sea: the node value is
// the direct evaluation itself, stored in single precision (each value rounded by at most 2^-24 = 6e-8 of
// itself; the 4 weights are 0, 1, 0, 0 to rounding), so the two agree within 1e-6 of the amplitude.
TEST(DecompositionTransferTable, EqualsTheDirectEvaluationOnANode) {
  WaveComponent c;
  c.amplitude = 1.0, c.omega = 0.8, c.waveNumber = 0.8 * 0.8 / kStandardGravity, c.direction = 0.0, c.phase = 0.3;
  const WaveField w({c});
  // The physical variant at one speed only (half-width 0), so that w_e is not interpolated either.
  DecompositionTableSettings oneSpeed;
  oneSpeed.speedHalfWidth = 0.0;
  for (auto variant : {DecompositionVariant::Physical, DecompositionVariant::Seed}) {
    const auto m = model(variant);
    const DecompositionTransferTable table(*m, w, 0.0, oneSpeed);
    for (double t : {0.0, 1.3, 2.9}) {
      const Vector6d direct = m->excitation(w, {4.0, 2.0}, 0.0, t, 0.0);
      const Vector6d tabulated = table.excitation({4.0, 2.0}, 0.0, t, 0.0);
      EXPECT_LT((tabulated - direct).norm(), 1e-6 * direct.norm()) << "t " << t;
    }
  }
}

// Outside the tabulated speed range the table says so and evaluates directly (bit for bit).
TEST(DecompositionTransferTable, SpeedsOutsideTheRangeAreEvaluatedDirectly) {
  const auto w = sea(8.0, 2.0, 16);
  const auto m = model(DecompositionVariant::Physical);
  DecompositionTableSettings s;
  s.speedHalfWidth = 1.0;
  const DecompositionTransferTable table(*m, *w, 4.0, s);
  EXPECT_TRUE(table.covers(3.0));
  EXPECT_TRUE(table.covers(5.0));
  EXPECT_FALSE(table.covers(5.01));
  EXPECT_FALSE(table.covers(2.99));
  const Vector6d direct = m->excitation(*w, {1, 2}, 0.3, 7.0, 8.0);
  EXPECT_EQ(table.excitation({1, 2}, 0.3, 7.0, 8.0), direct);
  // The seed variant is a zero-speed model: every speed is covered.
  const auto seedModel = model(DecompositionVariant::Seed); // the table refers to its model: keep it
  const DecompositionTransferTable seed(*seedModel, *w, 4.0, s);
  EXPECT_TRUE(seed.covers(100.0));
}

TEST(DecompositionTransferTable, RejectsBadSettings) {
  const auto w = sea(8.0, 2.0, 4);
  const auto m = model(DecompositionVariant::Physical);
  for (double accuracy : {0.0, -1e-3, 0.5, std::nan("")}) {
    DecompositionTableSettings s;
    s.accuracy = accuracy;
    EXPECT_THROW(DecompositionTransferTable(*m, *w, 0.0, s), Error) << accuracy;
  }
  DecompositionTableSettings s;
  s.speedHalfWidth = -1.0;
  EXPECT_THROW(DecompositionTransferTable(*m, *w, 0.0, s), Error);
  EXPECT_THROW(DecompositionTransferTable(*m, *w, std::nan(""), {}), Error);
  try {
    s.speedHalfWidth = 1.0, s.accuracy = 0.5;
    DecompositionTransferTable(*m, *w, 0.0, s);
    FAIL() << "accepted accuracy 0.5";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("accuracy 0.5"), std::string::npos) << e.what();
  }
}

namespace {
RigidBodyState stateAt(const HeadTransverseDecomposition& m, double t, double heading, double speed) {
  RigidBodyState s;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()));
  s.pose.rotation = turn * m.hull().equilibrium.rotation;
  s.pose.position = turn * m.hull().equilibrium.position + Eigen::Vector3d(20.0, -5.0, 0.1);
  s.centreOfGravity = m.hull().centreOfGravity;
  s.linearVelocity = speed * (turn * Eigen::Vector3d::UnitX());
  s.time = t;
  return s;
}
} // namespace

// The load: tabulated by default, within the contract of the direct option, and a new sea
// (setWaves) gives the new sea's loads (the table is rebuilt, not kept from the old sea).
TEST(DecompositionTransferTable, LoadUsesTheTableAndRebuildsItForANewSea) {
  for (auto variant : {DecompositionVariant::Physical, DecompositionVariant::Seed}) {
    const auto m = model(variant);
    const auto first = sea(8.0, 2.0, 32, 1), second = sea(11.0, -1.0, 32, 2);
    HeadTransverseDecompositionLoad tabulated(m, first), direct(m, first), fresh(m, second);
    direct.setEvaluation(DecompositionEvaluation::Direct);
    fresh.setEvaluation(DecompositionEvaluation::Direct);
    EXPECT_EQ(tabulated.table(), nullptr);
    double force = 0.0, error = 0.0;
    for (double t = 0.0; t < 20.0; t += 0.5) {
      const RigidBodyState s = stateAt(*m, t, 0.4, 2.0);
      const Wrench a = tabulated.compute(s, 0.02), b = direct.compute(s, 0.02);
      // Heave excitation about the weight m g (which both add identically).
      force = std::max(force, std::abs(b.force.z() - m->hull().mass * kStandardGravity));
      error = std::max(error, std::abs(a.force.z() - b.force.z()));
    }
    ASSERT_NE(tabulated.table(), nullptr);
    EXPECT_LT(error, 0.005 * force);

    tabulated.setWaves(second);
    EXPECT_EQ(tabulated.table(), nullptr);
    EXPECT_EQ(tabulated.waves(), second);
    double oldDifference = 0.0, newError = 0.0, newForce = 0.0;
    for (double t = 0.0; t < 20.0; t += 0.5) {
      const RigidBodyState s = stateAt(*m, t, 0.4, 2.0);
      const Wrench a = tabulated.compute(s, 0.02), b = fresh.compute(s, 0.02), old = direct.compute(s, 0.02);
      newForce = std::max(newForce, std::abs(b.force.z() - m->hull().mass * kStandardGravity));
      newError = std::max(newError, std::abs(a.force.z() - b.force.z()));
      oldDifference = std::max(oldDifference, std::abs(a.force.z() - old.force.z()));
    }
    EXPECT_LT(newError, 0.005 * newForce);
    // The two seas are different (Tp 8 s vs 11 s, other directions and phases): the old one's
    // loads are far from the new one's.
    EXPECT_GT(oldDifference, 0.2 * newForce);
    EXPECT_THROW(tabulated.setWaves(nullptr), Error);
  }
}

// Loads of one model share a table when they ask for the same sea and the same speed
// (DecompositionTableCache): a fleet started at rest builds one table, not one per ship. Another
// speed or another sea gets its own; a table goes when no load holds it. A shared table gives
// each load exactly what a table of its own would (the same table, bit for bit: a load of an
// identical model, whose cache is its own, gives the same wrench).
TEST(DecompositionTransferTable, LoadsOfOneModelShareATableForOneSeaAndSpeed) {
  const auto m = model(DecompositionVariant::Physical);
  const auto first = sea(8.0, 2.0, 16, 1), second = sea(11.0, -1.0, 16, 2);
  HeadTransverseDecompositionLoad a(m, first), b(m, first);
  auto c = std::make_unique<HeadTransverseDecompositionLoad>(m, first);
  auto d = std::make_unique<HeadTransverseDecompositionLoad>(m, second);
  const RigidBodyState rest = stateAt(*m, 1.0, 0.4, 0.0), moving = stateAt(*m, 1.0, 0.4, 3.0);
  const Wrench wa = a.compute(rest, 0.02), wb = b.compute(rest, 0.02);
  c->compute(moving, 0.02);
  d->compute(rest, 0.02);
  EXPECT_EQ(a.table(), b.table());
  EXPECT_NE(c->table(), a.table());
  EXPECT_NE(d->table(), a.table());
  EXPECT_EQ(m->tableCache().liveTables(), 3u);
  EXPECT_EQ(wa.force, wb.force);
  EXPECT_EQ(wa.moment, wb.moment);
  {
    const auto twin = std::make_shared<const HeadTransverseDecomposition>(*m);
    HeadTransverseDecompositionLoad alone(twin, first);
    const Wrench own = alone.compute(rest, 0.02);
    EXPECT_NE(alone.table(), a.table()); // a table refers to its own model object
    EXPECT_EQ(own.force, wa.force);
    EXPECT_EQ(own.moment, wa.moment);
  }
  c.reset(), d.reset();
  EXPECT_EQ(m->tableCache().liveTables(), 1u);
}

// The table is rebuilt around the present speed when the ship leaves its range.
TEST(DecompositionTransferTable, LoadRebuildsTheTableWhenTheSpeedLeavesItsRange) {
  const auto m = model(DecompositionVariant::Physical);
  HeadTransverseDecompositionLoad load(m, sea(8.0, 2.0, 16));
  DecompositionTableSettings s;
  s.speedHalfWidth = 1.0;
  load.setEvaluation(DecompositionEvaluation::Tabulated, s);
  load.compute(stateAt(*m, 0.0, 0.0, 0.0), 0.02);
  EXPECT_NEAR(load.table()->maxSpeed(), 1.0, 1e-12);
  load.compute(stateAt(*m, 0.1, 0.0, 6.0), 0.02);
  EXPECT_NEAR(load.table()->minSpeed(), 5.0, 1e-9);
  EXPECT_NEAR(load.table()->maxSpeed(), 7.0, 1e-9);
  s.accuracy = 0.0;
  EXPECT_THROW(load.setEvaluation(DecompositionEvaluation::Tabulated, s), Error);
}
