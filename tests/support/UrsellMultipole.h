#pragma once
// Ursell's (1949) multipole solution for a heaving half-immersed circular cylinder in deep water
// (F. Ursell, "On the heaving motion of a circular cylinder on the surface of a fluid", Q. J. Mech.
// Appl. Math. 2, 218-231), the reference the close-fit method is tested against. With polar
// coordinates about the centre on the free surface, y = r sin(theta), z = -r cos(theta) (theta from
// the downward vertical), nu = w^2 / g and the time factor e^{i w t}, the potential of the section
// heaving with unit velocity is a wave source at the centre plus wave-free multipoles,
//   phi = a G(P; 0) + sum_{m=1}^{N} p_m [cos(2 m theta) / r^{2m} + nu / (2m - 1) cos((2m - 1) theta) / r^{2m -
//   1}],
// each multipole satisfying nu phi - phi_z = 0 on z = 0 exactly and decaying without waves, the
// source G (FreeSurfaceGreenFunction.h: ln r1 + ln r2 + Gw, here 2 ln r + Gw) carrying the radiated
// waves. The coefficients are fitted by least squares to dphi/dr = n_z = -cos(theta) on r = R at
// collocation points (Ursell truncated and collocated the same series); the force follows as in
// CloseFitSection.h: a33 = -rho Re c, b33 = rho w Im c, c = int phi n_z dl over the whole contour.
// Convergence (R = 1, nu R = 1): 4, 8, 16 and 32 multipoles give a33 / (rho pi R^2 / 2) = 0.605205,
// 0.605027, 0.604987, 0.604979 and b33 / (rho pi R^2 w / 2) = 0.396588, 0.396409, 0.396362,
// 0.396349: 16 multipoles are converged to 3e-5 (the series converges slowly only at the waterline
// corner, which the integrated force hardly sees).
#include "hydro/core/Constants.h"
#include "hydro/seakeeping/strip/FreeSurfaceGreenFunction.h"

#include <Eigen/Dense>
#include <cmath>
#include <complex>

namespace hullwave::test {

struct SemicircleHeave {
  double addedMass = 0.0; ///< a33 / (rho pi R^2 / 2)
  double damping = 0.0;   ///< b33 / (rho pi R^2 w / 2)
};

/// Ursell's solution at nu R = `frequencyParameter` (> 0) with `multipoles` terms, collocated at
/// 5 points per unknown on the quarter circle.
inline SemicircleHeave ursellSemicircleHeave(double frequencyParameter, int multipoles = 16) {
  using cd = std::complex<double>;
  const double nu = frequencyParameter; // R = 1: the coefficients are non-dimensional
  const int unknowns = multipoles + 1, points = 5 * unknowns;
  // Basis function j (0: the source, m >= 1: multipole m) or its radial derivative at r = 1.
  const auto basis = [nu](double theta, int j, bool radialDerivative) -> cd {
    const double y = std::sin(theta), z = -std::cos(theta);
    if (j == 0) {
      const auto g = seakeeping::regularWaveGreenFunction(y, z, 0.0, 0.0, nu);
      return radialDerivative ? g.dy * y + g.dz * z + 2.0 : g.value; // + d/dr (2 ln r) = 2 at r = 1
    }
    const double m = j;
    return radialDerivative ? -2.0 * m * std::cos(2.0 * m * theta) - nu * std::cos((2.0 * m - 1.0) * theta)
                            : std::cos(2.0 * m * theta) + nu / (2.0 * m - 1.0) * std::cos((2.0 * m - 1.0) * theta);
  };
  Eigen::MatrixXcd A(points, unknowns);
  Eigen::VectorXcd b(points);
  for (int i = 0; i < points; ++i) {
    const double theta = (i + 0.5) / points * kPi / 2.0; // the flow is symmetric: one quarter
    for (int j = 0; j < unknowns; ++j) A(i, j) = basis(theta, j, true);
    b(i) = -std::cos(theta);
  }
  const Eigen::VectorXcd coefficients = A.colPivHouseholderQr().solve(b);
  // c = 2 int_0^{pi/2} phi (-cos theta) dtheta by the midpoint rule (smooth periodic-like integrand).
  const int quadrature = 400;
  cd c = 0.0;
  for (int i = 0; i < quadrature; ++i) {
    const double theta = (i + 0.5) / quadrature * kPi / 2.0;
    cd phi = 0.0;
    for (int j = 0; j < unknowns; ++j) phi += coefficients(j) * basis(theta, j, false);
    c += 2.0 * phi * (-std::cos(theta)) * (kPi / 2.0 / quadrature);
  }
  // a33 = -rho Re c and b33 = rho w Im c over rho pi / 2 and rho pi w / 2 (R = 1).
  return {-c.real() / (kPi / 2.0), c.imag() / (kPi / 2.0)};
}

} // namespace hullwave::test
