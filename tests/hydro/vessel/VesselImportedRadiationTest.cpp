// SPDX-License-Identifier: MIT
// radiation.method wamit on the box barge (meshes/box_barge.stl, 30 x 10 m at 2 m draft) with a
// small WAMIT run written by the test (no shared data needed): the excitation table's interpolation
// and mirror image, the run's A_inf in the implicit added mass, the loads it adds, and the errors
// for a missing or corrupt file, a hull that is not the run's body and a sea outside the run.
// Not covered here: the time-domain response (tests/plugin/WamitVesselRaoTest.cpp, on WAMIT's FPSO).
#include "hydro/vessel/VesselImportedRadiation.h"

#include "hydro/core/Constants.h"
#include "hydro/core/Error.h"
#include "hydro/forces/DiffractionForce.h"
#include "hydro/vessel/Vessel.h"
#include "support/TestHelpers.h"
#include "tests/hydro/vessel/BoxBargeVessel.h"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace hullwave::vessel {
namespace {

constexpr double kRho = 1025.0;

struct TempRun {
  std::filesystem::path dir;
  explicit TempRun(const std::string& name) {
    dir =
        std::filesystem::temp_directory_path() / ("hullwave_imported_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
  }
  ~TempRun() { std::filesystem::remove_all(dir); }
  std::filesystem::path stem() const { return dir / "box"; }
  void write(const std::string& ext, const std::string& text) const {
    std::ofstream(stem().string() + ext) << text;
  }
};

// A run of the box (ULEN 1): A33 = 1.5 / 1.2 (zero / infinite frequency) in units of rho L^3,
// B33 at 4 .. 20 s, the heave and pitch exciting forces at 0, 90 and 180 deg, C33 = 300 rho g
// (the box's waterplane L B) in the .hst.
void writeBoxRun(const TempRun& r, double c33 = 300.0) {
  std::string one = "  -1.0  3  3  1.5E+02\n   0.0  3  3  1.2E+02\n";
  std::string three;
  for (double T : {4.0, 6.0, 8.0, 10.0, 14.0, 20.0}) {
    const double w = 2 * kPi / T;
    one += std::to_string(T) + " 3 3 1.3E+02 " + std::to_string(60.0 * w * std::exp(-w)) + "\n";
    for (double beta : {0.0, 90.0, 180.0})
      three += std::to_string(T) + " " + std::to_string(beta) + " 3 250.0 10.0 246.2 43.4\n" + std::to_string(T) +
               " " + std::to_string(beta) + " 5 100.0 -80.0 17.4 -98.5\n";
  }
  r.write(".1", one);
  r.write(".3", three);
  r.write(".hst", "3 3 " + std::to_string(c33) + "\n4 4 950.0\n5 5 22500.0\n");
}

VesselSettings boxBarge(const TempRun& run) {
  VesselSettings s = boxBargeVessel();
  s.radiation.method = "wamit";
  s.radiation.imported.path = run.stem();
  return s;
}

VesselSea sea(double period, double directionDeg) {
  auto waves = std::make_shared<const WaveField>(WaveField::regular(0.5, period, degToRad(directionDeg)));
  return {waves, 0.0, period, 1};
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// Bilinear interpolation is exact on data linear in w and beta; the mirror image of beta < 0 flips
// sway, roll and yaw only; outside the periods or headings is an error naming both ranges.
TEST(VesselImportedRadiation, ExcitationIsBilinearAndMirroredForNegativeHeadings) {
  WamitWaveTable t;
  t.periods = {2 * kPi / 1.0, 2 * kPi / 0.5}; // w = 1.0, 0.5 rad/s, in file order
  t.headings = {0.0, 90.0};
  for (double T : t.periods)
    for (double beta : t.headings) {
      const double w = 2 * kPi / T;
      ComplexVector6d v;
      for (int i = 0; i < 6; ++i) v[i] = std::complex<double>(i + 10 * w + beta / 90.0, -2 * w + i * beta / 90.0);
      t.values.push_back(v);
    }
  const ComplexVector6d x = interpolateExcitation(t, 0.8, 30.0, "");
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(x[i].real(), i + 8.0 + 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(x[i].imag(), -1.6 + i / 3.0, 1e-12);
  }
  const ComplexVector6d m = interpolateExcitation(t, 0.8, -30.0, "");
  for (int i = 0; i < 6; ++i) EXPECT_EQ(m[i], (i == 1 || i == 3 || i == 5) ? -x[i] : x[i]) << i;
  // 390 deg is 30 deg.
  EXPECT_EQ(interpolateExcitation(t, 0.8, 390.0, "")[2], x[2]);
  const std::string low = errorOf([&] { interpolateExcitation(t, 0.2, 30.0, "run.3: "); });
  EXPECT_NE(low.find("run.3: the run's exciting forces cover periods 6.28319 to 12.5664 s"), std::string::npos)
      << low;
  const std::string side = errorOf([&] { interpolateExcitation(t, 0.8, 120.0, "run.3: "); });
  EXPECT_NE(side.find("headings 0 to 90 deg"), std::string::npos) << side;
}

// The run's infinite-frequency added mass (the PER = 0 line: 1.2e2 rho L^3) is the hull's implicit
// A33 (moving it from O to G leaves the heave entry alone); the memory force and the excitation
// load are added; with excitation off, only the memory.
TEST(VesselImportedRadiation, RunsAddedMassMemoryAndExcitationAreTheVesselsRadiation) {
  TempRun run("build");
  writeBoxRun(run);
  const Vessel v(boxBarge(run), sea(8.0, 180.0));
  EXPECT_NEAR(v.radiation().addedMass(2, 2), 1.2e2 * kRho, 1e-9 * kRho);
  ASSERT_EQ(v.loads().size(), 2u);
  EXPECT_EQ(v.loads()[0]->name(), "cummins");
  EXPECT_EQ(v.loads()[1]->name(), "diffraction");
  VesselSettings off = boxBarge(run);
  off.radiation.imported.excitation = false;
  const Vessel quiet(off, sea(8.0, 180.0));
  ASSERT_EQ(quiet.loads().size(), 1u);
  EXPECT_EQ(quiet.loads()[0]->name(), "cummins");
}

TEST(VesselImportedRadiation, MissingOrCorruptFilesAndAForeignHullAreErrorsNamingTheKeyAndFile) {
  TempRun run("errors");
  const std::string stem = run.stem().string();
  const auto build = [&](double period, double direction) {
    return errorOf([&] { Vessel v(boxBarge(run), sea(period, direction)); });
  };
  // No files at all.
  std::string e = build(8.0, 180.0);
  EXPECT_NE(e.find("box: radiation.wamit.path: " + stem + ".1"), std::string::npos) << e;
  // A corrupt .3 (a token that is not a number).
  writeBoxRun(run);
  run.write(".3", "8.0 180.0 3 x 10.0 246.2 43.4\n");
  e = build(8.0, 180.0);
  EXPECT_NE(e.find("box: radiation.wamit.path: " + stem + ".3:1: 'x' is not a finite number"), std::string::npos)
      << e;
  // The .hst of another body (twice the waterplane).
  writeBoxRun(run, 600.0);
  e = build(8.0, 180.0);
  EXPECT_NE(e.find(stem + ".hst: C33 = "), std::string::npos) << e;
  EXPECT_NE(e.find("the hull mesh is not the run's body"), std::string::npos) << e;
  // A sea outside the run's periods (30 s: the run stops at 20 s).
  writeBoxRun(run);
  e = build(30.0, 180.0);
  EXPECT_NE(e.find(stem + ".3: the run's exciting forces cover periods 4 to 20 s"), std::string::npos) << e;
  // Settings: no path, a non-positive ULEN, the decomposition model.
  VesselSettings s = boxBarge(run);
  s.radiation.imported.path.clear();
  e = errorOf([&] { Vessel v(s, sea(8.0, 180.0)); });
  EXPECT_NE(e.find("box: radiation.wamit.path: no run given"), std::string::npos) << e;
  s = boxBarge(run);
  s.radiation.imported.ulen = 0.0;
  e = errorOf([&] { Vessel v(s, sea(8.0, 180.0)); });
  EXPECT_NE(e.find("box: radiation.wamit.ulen_m:"), std::string::npos) << e;
  s = boxBarge(run);
  s.forceModel = "head-transverse";
  e = errorOf([&] { Vessel v(s, sea(8.0, 180.0)); });
  EXPECT_NE(e.find("box: radiation.method: wamit goes with force_model pressure"), std::string::npos) << e;
}

// A NEMOH run of the box (dimensional, Results/ of a run folder; heave only, head seas): NEMOH's
// e^{-i w t} amplitudes are conjugated to WAMIT's e^{+i w t} by the reader (NemohResults.h), so the
// excitation load's transfer plus the pressure model's linear Froude-Krylov force is conj(|F| e^{i
// angle}) at the wave's frequency (an exact node: no interpolation), to rounding.
TEST(VesselImportedRadiation, NemohRunsExcitationIsConjugatedToTheVesselsTimeConvention) {
  TempRun run("nemoh");
  std::filesystem::create_directories(run.dir / "Results");
  std::string rad = "VARIABLES=\"w (rad/s)\"\n\"A   1   3\" \"B   1   3\"\n"
                    "Zone t=\"Motion of body   1 in DoF   3\",I=     4,F=POINT\n";
  std::string exc = "VARIABLES=\"w (rad/s)\"\n\"abs(F   1   3)\" \"angle(F   1   3)\"\n"
                    "Zone t=\"Excitation force - beta =  180.000\",I=     4,F=POINT\n";
  for (double w : {0.5, 1.0, 1.5, 2.0}) {
    rad += std::to_string(w) + " 1.2E+05 " + std::to_string(5e4 * w * std::exp(-w)) + "\n";
    exc += std::to_string(w) + " 2.5E+06 0.6\n";
  }
  std::ofstream(run.dir / "Results" / "RadiationCoefficients.tec") << rad;
  std::ofstream(run.dir / "Results" / "ExcitationForce.tec") << exc;
  VesselSettings s = boxBarge(run);
  s.radiation.method = "nemoh";
  s.radiation.imported.path = run.dir;
  const VesselSea waves = sea(2 * kPi / 1.0, 180.0);
  const Vessel v(s, waves);
  ASSERT_EQ(v.loads().size(), 2u);
  const auto excitation = std::dynamic_pointer_cast<DiffractionForce>(v.loads()[1]);
  ASSERT_TRUE(excitation);
  const WaveComponent& c = waves.waves->components().at(0);
  const ComplexVector6d fk =
      linearFroudeKrylov(v.mesh(), v.massProperties(), v.equilibrium().pose, Eigen::Vector3d::Zero(), c.omega,
                         c.waveNumber, kPi, waves.waves->settings());
  const std::complex<double> total = excitation->transfer().at(0)[2] + fk[2];
  const std::complex<double> expected = std::conj(std::polar(2.5e6, 0.6));
  EXPECT_NEAR(total.real(), expected.real(), 1e-6 * 2.5e6);
  EXPECT_NEAR(total.imag(), expected.imag(), 1e-6 * 2.5e6);
  // A folder without the run.
  s.radiation.imported.path = run.dir / "missing";
  const std::string e = errorOf([&] { Vessel m(s, waves); });
  EXPECT_NE(e.find("box: radiation.nemoh.path: "), std::string::npos) << e;
}

// The vessel at its start pose turned about the vertical through G by `degrees`, at rest.
RigidBodyState turnedAtRest(const Vessel& v, double degrees) {
  RigidBodyState s;
  s.centreOfGravity = v.massProperties().centreOfGravity;
  s.pose.rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(degToRad(degrees), Eigen::Vector3d::UnitZ())) * v.start().rotation;
  s.pose.position = v.start().toWorld(s.centreOfGravity) - s.pose.rotation * s.centreOfGravity;
  return s;
}

// The excitation follows the hull's heading (issue 12, item 3): the box run's headings 0, 90 and
// 180 deg, mirrored, cover the circle. A vessel built at heading 0 and turned by 40 deg rebuilds
// its table for 40 deg, and its load then equals that of a vessel built at 40 deg, at the same
// state, within 1e-9 of the load (the same arithmetic on the same relative headings; only the
// order of the memoised values differs). The load is not zero (the comparison means something),
// and the table of 0 deg differs from it by more than 5 %.
TEST(VesselImportedRadiation, ExcitationFollowsTheHullsHeading) {
  TempRun run("heading");
  writeBoxRun(run);
  const VesselSea waves = sea(8.0, 150.0);
  VesselSettings turned = boxBarge(run), built = boxBarge(run);
  built.ship.heading = degToRad(40.0);
  Vessel a(turned, waves), b(built, waves);
  auto& da = dynamic_cast<DiffractionForce&>(*a.loads()[1]);
  auto& db = dynamic_cast<DiffractionForce&>(*b.loads()[1]);
  RigidBodyState s = turnedAtRest(a, 40.0);
  s.time = 3.0;
  const Sea sharedSea(waves.waves);
  const Wrench before = da.compute(s, 0.05); // the table of 0 deg, kept: compute() does not follow
  const Wrench fa = da.computeInSea(s, StepContext{sharedSea, 0.05});
  const Wrench fb = db.computeInSea(s, StepContext{sharedSea, 0.05});
  EXPECT_EQ(da.tableBuilds(), 2u);
  EXPECT_NEAR(da.tableHeading(), degToRad(40.0), 1e-12);
  const double size = fb.force.norm() + fb.moment.norm() / 30.0;
  ASSERT_GT(fb.force.norm(), 1.0);
  EXPECT_LT((fa.force - fb.force).norm() + (fa.moment - fb.moment).norm() / 30.0, 1e-9 * size);
  EXPECT_GT((before.force - fb.force).norm() + (before.moment - fb.moment).norm() / 30.0, 0.05 * size);
}

// A run whose headings do not cover the circle (0 and 90 deg: with their mirror images, -90 to 90)
// keeps the table of the start heading: a turn does not rebuild it.
TEST(VesselImportedRadiation, ARunOfTooFewHeadingsKeepsTheStartHeadingsTable) {
  TempRun run("few_headings");
  writeBoxRun(run);
  std::string three;
  for (double T : {4.0, 6.0, 8.0, 10.0, 14.0, 20.0})
    for (double beta : {0.0, 90.0})
      three += std::to_string(T) + " " + std::to_string(beta) + " 3 250.0 10.0 246.2 43.4\n";
  run.write(".3", three);
  Vessel v(boxBarge(run), sea(8.0, 30.0));
  auto& d = dynamic_cast<DiffractionForce&>(*v.loads()[1]);
  const RigidBodyState s = turnedAtRest(v, 20.0);
  const Sea sharedSea(v.sea().waves);
  d.computeInSea(s, StepContext{sharedSea, 0.05});
  EXPECT_EQ(d.tableBuilds(), 1u);
  EXPECT_NEAR(d.tableHeading(), 0.0, 1e-12);
}

} // namespace
} // namespace hullwave::vessel
