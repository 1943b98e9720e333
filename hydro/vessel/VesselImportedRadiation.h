// SPDX-License-Identifier: MIT
#pragma once
// A panel code's run (WAMIT .1/.3/.hst or NEMOH Results/) as a vessel's radiation source
// (VesselSettings::radiation.method wamit | nemoh), in the time domain:
// - Radiation: Cummins' equation with the run's B(w) (RetardationFunction.h, fitted by
//   StateSpaceRadiation.h, applied by CumminsRadiation.h at the run's body origin O) and its A_inf
//   (the PER = 0 line, else Ogilvie's estimate) in the implicit added mass about G. The hull's own
//   body-exact pressure integration gives the hydrostatics and the Froude-Krylov force, as for
//   strip theory.
// - Excitation: the first-order exciting force X(w, beta) of the run (.3 / ExcitationForce.tec, per
//   unit wave amplitude, phase relative to the crest at O) of every wave component at its heading
//   relative to the bow, less the linear Froude-Krylov part X_FK the pressure model already
//   integrates, as a DiffractionForce (DiffractionForce.h) that follows the hull's heading (its
//   table made again when the heading turns by more than 1 deg, on a 1-deg grid) and the sea. A run
//   whose headings and their mirror images do not cover the circle keeps the table of the start
//   heading (it cannot follow a turn; its headings outside the run would be errors in the step).
//   The run is at zero speed: the excitation does not change with the hull's speed.
//     F(t) = Re sum_n a_n (X(w_n, beta_n) - X_FK(w_n, beta_n)) exp(i (w_n t - k_n . x_O - eps_n)).
//   X_FK is the pressure model's own linearisation at the upright rest pose (central differences
//   in the wave amplitude at two phases), so that the pressure model plus this load is the run's X
//   for small waves whatever the mesh (Journee & Massie 2001, "Offshore Hydromechanics", ch. 6:
//   the exciting force is the sum of the Froude-Krylov and diffraction parts). X between the run's
//   periods and headings is interpolated bilinearly (real and imaginary parts); headings the run
//   lacks in (-180, 0) are its headings in (0, 180) mirrored (sway, roll and yaw change sign), which
//   assumes a hull symmetric about its centre plane. A component outside the run's periods or
//   headings is an Error: panel data are not extrapolated.
// Deep water is assumed (the run's and the sea's depth are not compared). The run's .hst, when
// present, checks the hull: its C33 must be within 5 % of rho g A_wp of the hull's waterplane at
// rest (the mesh is the run's body and ULEN is right), else an Error.
#include "hydro/seakeeping/WamitOutput.h"
#include "hydro/vessel/VesselRadiation.h"

#include <optional>
#include <string>

namespace hullwave::vessel {

/// The run of settings.radiation.imported, dimensional (rho, g of the sea; ULEN of the settings).
struct ImportedRun {
  WamitRadiation radiation;
  WamitWaveTable excitation;                                ///< empty when imported.excitation is off
  std::optional<Matrix6d> restoring;                        ///< WAMIT's .hst when present (NEMOH: KH.dat / Kh.dat)
  std::string radiationFile, excitationFile, restoringFile; ///< for the errors
};

/// Reads the run. Throws Error "<source>: radiation.<method>.path: <reader's error>".
ImportedRun readImportedRun(const VesselSettings& settings, double density, double gravity);

/// X(w, beta) of the table (beta in degrees, the waves' direction relative to the bow), bilinear in
/// w and beta; the mirror image for a beta in (-180, 0) the table lacks. Throws Error (prefixed by
/// `where`) outside the table's periods or headings.
ComplexVector6d interpolateExcitation(const WamitWaveTable& table, double omega, double heading,
                                      const std::string& where);

/// The pressure model's linear Froude-Krylov force of a unit-amplitude wave of frequency `omega`,
/// wave number `waveNumber`, travelling toward `heading` (rad, relative to the bow) on the hull at
/// rest (heading 0), body axes, about `origin` (mesh frame), phase relative to the crest at the
/// origin (e^{i w t}).
ComplexVector6d linearFroudeKrylov(const TriangleMesh& mesh, const MassProperties& mp, const Pose& rest,
                                   const Eigen::Vector3d& origin, double omega, double waveNumber, double heading,
                                   const WaveFieldSettings& waveSettings);

/// Whether the table's headings, turned by full circles and mirrored, cover every heading
/// (interpolateExcitation succeeds from -180 to 180 deg).
bool coversEveryHeading(const WamitWaveTable& table, const std::string& where);

/// X - X_FK as a DiffractionTransferFunction of (w, relative heading, speed: ignored), each value
/// computed once and kept. Errors of interpolateExcitation (prefixed by `where`) are thrown from
/// the call.
DiffractionTransferFunction importedDiffractionFunction(const WamitWaveTable& table, const TriangleMesh& mesh,
                                                        const MassProperties& mp, const Pose& rest,
                                                        const Eigen::Vector3d& origin,
                                                        const WaveFieldSettings& waveSettings,
                                                        const std::string& where);

/// The vessel's radiation from the run (see the top of this file).
VesselRadiation importedRadiation(const VesselSettings& settings, const TriangleMesh& mesh,
                                  const MassProperties& mp, const FloatingEquilibrium& eq, const VesselSea& sea);

} // namespace hullwave::vessel
