// SPDX-License-Identifier: MIT
#pragma once
// The head/transverse decomposition's excitation, tabulated once per sea and hull (issue 18).
//
// HeadTransverseDecomposition::excitation integrates every wave component over every strip at
// every call. None of that depends on the ship's state except through the component's relative
// heading beta = th - psi and, in the physical variant, the encounter frequency
// w_e = |w - k U cos beta|, which enters only the heave and pitch radiation terms. This table holds,
// per component, the complex excitation (amplitude and phase relative to the crest at G, as
// PartResponse::excitation) at nodes of beta (and of w_e for heave and pitch), and a step costs,
// per component, one complex exponential for the phase and 16 (seed variant: 2 x 16) to 48 real x
// complex multiply-adds. The time and position phase is exact, as in the direct evaluation.
//
// Interpolation: cubic Lagrange through the 4 nearest nodes of a uniform grid (values only, no
// derivatives: a node's value is exactly the direct evaluation). Its error on the middle interval
// is |f - p| <= (9/16) / 4! h^4 max|f''''| = 0.0234 h^4 max|f''''| (the node polynomial
// (t+1) t (t-1) (t-2) peaks at 9/16 inside [0, 1]), and twice that on an end interval of a
// one-sided stencil (max |t (t-1) (t-2) (t-3)| on [0, 1] is 1). The excitation of a component is a
// strip sum of terms f_s e^{i kappa_s cos beta} (kappa_s = k x_s) times slowly varying factors
// (sinc(k B sin(beta) / 2), the seed variant's |cos beta|, w |cos beta|), so |f''''| <= K^4 sum |f_s|
// with K = k max|x_s| + k B / 2 + 1 (the 1 for the O(1)-in-beta factors); the grid spacing is
// h = (e_c / (0.0469 S_c))^{1/4} / K for an error e_c, S_c = sum |f_s| (taken as the heave strip
// sum a sum rho g B e^{-k T*} dx; in the seed variant without e^{-k T*}, as its parts' decay
// k cos^2 beta vanishes at beam seas). The error allowed is e_c = accuracy x max(S_c, S_rss / sqrt(n)),
// S_rss the root sum square of the n components' S_c: a component that carries a fair share of the
// load is held to `accuracy` of itself, one far below (the short waves of the spectrum's tail,
// whose e^{-k T} makes them negligible, and which need the most nodes) to its share of the total.
// Random phases make the components' errors add in quadrature, like their amplitudes, so the total
// error is <= sqrt(2) accuracy S_rss. With the default accuracy 8e-4, h = 0.36 / K for the
// important components (about 100 nodes around for the 70 m ship in an 8 s sea's peak waves, 16 at
// least). tests/hydro/forces/DecompositionTransferTableTest.cpp checks the 0.5 % contract against
// the direct evaluation between nodes and over a steady turn.
//  - Physical variant: one periodic grid over beta in [0, 2 pi) (the excitation is smooth in beta).
//    Heave and pitch also on a grid of w_e over the range the speeds [U0 - dU, U0 + dU] reach
//    (|w - k U cos beta| for all beta), spacing from the same rule with
//    K = w_e,max (B + 4 T) / g + 1 (the radiation term's b33(w_e) ~ sin^2(w_e^2 B / 2g)
//    e^{-2 w_e^2 T* / g}: the derivatives of its exponents). covers(U) says whether U is inside; the
//    load rebuilds the table around the present speed when it is not.
//  - Seed variant: zero speed, no w_e. The parts' amplitudes a |cos beta|, a |sin beta| have kinks
//    at the quadrant boundaries, so each quadrant has its own grid with nodes on its ends and a
//    one-sided stencil at them.
// The values are stored in single precision (relative rounding 6e-8, far inside the 0.5 % contract),
// which halves the table's memory and the cache traffic of a step; interpolation and sums are in
// double. kinematicMotion (the responses X) is not tabulated: the load only needs the excitation.
//
// The physical variant's step (the real-time path) is laid out for SIMD: the per-component data it
// reads are arrays (structure of arrays), the periodic heading grid is stored with one node before
// and two after the turn (copies), so that a stencil's four rows are consecutive in memory with no
// wrap-around, and a row holds the four heading-only DOFs (8 floats) or, for heave and pitch, the
// taps of both DOFs side by side (4 floats per w_e node). A step then makes three passes over the
// components: the phases (k . x - w t + eps, with FastMath's vectorisable sin and cos, 5e-15
// absolute), the stencils (heading fraction, w_e and the rows' offsets), and the interpolation
// (about 1 + 4 cache lines read per component). The passes are compiled twice, for the x86-64
// baseline and for AVX2 + FMA, and the clone is picked once from the CPU's features (as
// WaveField.cpp's kernel is). The baseline interpolates in double; the AVX2 clone in single
// precision, 8 floats to a register (4 + 8 multiply-adds per component), as the table is stored,
// and sums the components in double: the two differ by about 1e-7 of the amplitude (the
// weights' and sums' single-precision rounding), far inside the 0.5 % contract. No allocation in
// the step: the passes work on chunks of 64 components in arrays on the stack.
#include "hydro/forces/HeadTransverseDecomposition.h"

#include <vector>

namespace hullwave {

class DecompositionTransferTable {
public:
  /// Tabulates every component of `waves` for `model` (kept by reference: it must outlive the
  /// table) at speeds around `speed` (m/s; ignored by the seed variant). Throws Error for accuracy
  /// outside (0, 0.1], a negative or non-finite speed half-width or a non-finite speed.
  DecompositionTransferTable(const HeadTransverseDecomposition& model, const WaveField& waves, double speed = 0.0,
                             DecompositionTableSettings settings = {});

  /// Whether forward speed U (m/s) is within the tabulated range (always true for the seed variant).
  bool covers(double forwardSpeed) const;
  /// The same wrench as HeadTransverseDecomposition::excitation (body axes [F1..F3, M4..M6]),
  /// interpolated. A speed outside the range is evaluated directly (HeadTransverseDecomposition::excitation).
  Vector6d excitation(const Eigen::Vector2d& position, double heading, double time,
                      double forwardSpeed = 0.0) const;

  /// Stored complex values (memory: 8 bytes each, single precision).
  std::size_t valueCount() const { return values_.size(); }
  double minSpeed() const { return minSpeed_; }
  double maxSpeed() const { return maxSpeed_; }

private:
  struct Component {
    double amplitude, omega, waveNumber, phase, cosDirection, sinDirection, direction;
    int headingNodes = 0;   // physical: around the circle; seed: per quadrant, ends included
    int frequencyNodes = 1; // physical: w_e nodes for heave and pitch
    double frequencyStart = 0.0, frequencyStep = 0.0;
    std::size_t offset = 0; // into values_
    double accuracy = 0.0;  // the error allowed relative to this component's weight S_c
  };
  void buildPhysical(Component& c);
  void buildSeed(Component& c);
  void buildPhysicalStep();
  Vector6d physicalExcitation(const Eigen::Vector2d& position, double heading, double time, double U) const;
  Vector6d seedExcitation(const Eigen::Vector2d& position, double heading, double time) const;

  const HeadTransverseDecomposition& model_;
  const WaveField& waves_;
  DecompositionTableSettings settings_;
  double minSpeed_ = 0.0, maxSpeed_ = 0.0;
  double phaseRate_ = 0.0;       // max |x_s| + B_max / 2 over the strips, m
  double frequencyLength_ = 0.0; // B_max + 4 T_max, m
  std::vector<Component> components_;
  std::vector<std::complex<float>> values_;
  // The physical variant's step data, one entry per component with a non-zero amplitude
  // (structure of arrays, header comment).
  struct PhysicalStep {
    std::vector<double> kx, ky, omega, phase; // the phase k . x - w t + eps
    std::vector<double> direction, cosDirection, sinDirection, waveNumber;
    std::vector<double> headingNodes;                   // N, as a double
    std::vector<double> frequencyStart, frequencyScale; // w_e node coordinate (w_e - start) * scale
    std::vector<double> frequencyLast;                  // M - 1
    std::vector<int> frequencyNodes;                    // M
    std::vector<double> headingOffset, frequencyOffset; // into values_, in floats
    std::vector<double> frequencyStride;                // 4 M floats
  };
  PhysicalStep step_;
};

} // namespace hullwave
