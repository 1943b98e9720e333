// `radiation: method: strip` through the scenario runner: frequency-dependent radiation of the
// hull's own strip theory in the time domain (Cummins' equation, demos/scenario/ScenarioSimulation.cpp),
// and the keys it refuses.
#include "support/TestHelpers.h"

#include <cmath>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using hullwave::test::runCli;
using hullwave::test::temporaryDirectory;
using hullwave::test::writeFile;

namespace {

// The shipped 1k-triangle parabolic Wigley hull (L 3 m) in a regular head wave of lambda = 3 L.
std::string wigleyScenario(const std::string& sea, const std::string& extra = "") {
  return "hull:\n  sidecar: wigley_parabolic_1k.yaml\n" + sea + "radiation:\n  method: strip\n" + extra +
         "duration_s: 40\nstatistics_from_s: 20\ntime_step_s: 0.01\noutput_interval_s: 0.02\n";
}

struct StripRun {
  int exitCode;
  std::string err;
  nlohmann::json summary;
};

StripRun runScenario(const std::string& yaml) {
  const auto dir = temporaryDirectory();
  const auto file = writeFile(dir, "wigley.yaml", yaml);
  const auto r = runCli("run '" + file.string() + "' --out '" + (dir / "out").string() + "' --quiet");
  StripRun out{r.exitCode, r.err, {}};
  if (r.exitCode == 0) out.summary = nlohmann::json::parse(hullwave::test::readFile(dir / "out" / "summary.json"));
  return out;
}

} // namespace

TEST(ScenarioStripRadiation, CalmWaterStaysAtRest) {
  // Released at its equilibrium with no waves, the hull has no velocity, so the memory force is
  // zero and nothing moves: heave and pitch stay below 1e-6 m and 1e-4 deg (rounding only).
  const StripRun r = runScenario(wigleyScenario("sea:\n  spectrum: calm\n"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* dof : {"heave", "surge", "sway"}) {
    EXPECT_LT(std::abs(r.summary[dof]["max"].get<double>()), 1e-6) << dof;
    EXPECT_LT(std::abs(r.summary[dof]["min"].get<double>()), 1e-6) << dof;
  }
  EXPECT_LT(std::abs(r.summary["pitch"]["max"].get<double>()), 1e-4);
}

TEST(ScenarioStripRadiation, LongHeadWaveIsFollowed) {
  // lambda = 3 L (T 2.40 s, k = 0.698 /m), H = 0.045 m: the hull follows the long wave. Measured:
  // heave amplitude (sqrt 2 std) 0.98 of the wave amplitude and pitch 1.02 of the wave slope k a;
  // strip theory's frequency-domain RAO with its diffraction force (`hullwave rao`) is 0.90 and
  // 0.96 here: the pressure model has no diffraction (docs/seakeeping.md). Asserted: within 10 %
  // of the long-wave limits (1 and k a), the size of the O((k L)^2) corrections at lambda = 3 L.
  const StripRun r = runScenario(
      wigleyScenario("sea:\n  spectrum: regular\n  height_m: 0.045\n  period_s: 2.4\n  direction_deg: 180\n"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const double a = 0.0225, k = 4.0 * M_PI * M_PI / (9.80665 * 2.4 * 2.4);
  const double heave = std::sqrt(2.0) * r.summary["heave"]["std"].get<double>();
  const double pitch = std::sqrt(2.0) * r.summary["pitch"]["std"].get<double>() * M_PI / 180.0;
  EXPECT_NEAR(heave / a, 1.0, 0.10);
  EXPECT_NEAR(pitch / (k * a), 1.0, 0.10);
}

TEST(ScenarioStripRadiation, RefusesTheKeysItDoesNotUse) {
  const std::string calm = "sea:\n  spectrum: calm\n";
  const StripRun damping = runScenario(wigleyScenario(calm, "  critical_damping: [0, 0, 0.1, 0, 0.1, 0]\n"));
  EXPECT_EQ(damping.exitCode, 2);
  EXPECT_NE(damping.err.find("radiation.critical_damping"), std::string::npos) << damping.err;
  const StripRun fractions = runScenario(wigleyScenario(calm, "  added_mass_fraction: [0, 0, 1, 0, 1, 0]\n"));
  EXPECT_EQ(fractions.exitCode, 2);
  EXPECT_NE(fractions.err.find("radiation.added_mass_fraction"), std::string::npos) << fractions.err;
  const StripRun seed =
      runScenario("force_model: seed001\n" +
                  wigleyScenario("sea:\n  spectrum: regular\n  height_m: 0.045\n  period_s: 2.4\n"));
  EXPECT_EQ(seed.exitCode, 2);
  EXPECT_NE(seed.err.find("force_model: pressure"), std::string::npos) << seed.err;
}
