// Frank's close-fit source method with Ohmatsu's lid; formulas and sources in CloseFitSection.h.
#include "hydro/seakeeping/strip/CloseFitSection.h"

#include "hydro/core/Error.h"
#include "hydro/seakeeping/strip/FreeSurfaceGreenFunction.h"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <string>

namespace hullwave::seakeeping {
namespace {

using Complex = std::complex<double>;

struct LogIntegral {
  double value = 0.0;       ///< int_A^B ln |P - Q| dl_Q
  Eigen::Vector2d gradient; ///< with respect to P
};

// Closed form over a straight segment, in its local axes t (along A -> B) and nl (to the right of
// t): with u = s - xi, int ln sqrt(u^2 + eta^2) du = u ln sqrt(u^2 + eta^2) - u + eta atan(u / eta);
// d/dxi = ln(rA / rB), d/deta = atan(u2/eta) - atan(u1/eta), the angle the segment subtends, which
// tends to pi at the segment's own midpoint seen from the side `selfNormal` points to (given when P
// is that midpoint; the panel's orientation does not matter then).
LogIntegral logSegmentIntegral(const Eigen::Vector2d& P, const Eigen::Vector2d& A, const Eigen::Vector2d& B,
                               const Eigen::Vector2d* selfNormal) {
  const bool onSegment = selfNormal != nullptr;
  const Eigen::Vector2d d = B - A;
  const double L = d.norm();
  const Eigen::Vector2d t = d / L, nl(t.y(), -t.x());
  const double xi = (P - A).dot(t), eta = onSegment ? 0.0 : (P - A).dot(nl);
  const double u1 = -xi, u2 = L - xi;
  const double tiny = 1e-12 * L;
  auto antiderivative = [&](double u) {
    const double r2 = u * u + eta * eta;
    double v = -u;
    if (r2 > 0.0) v += 0.5 * u * std::log(r2);
    if (std::abs(eta) > tiny) v += eta * std::atan(u / eta);
    return v;
  };
  LogIntegral out;
  out.value = antiderivative(u2) - antiderivative(u1);
  const double ra2 = u1 * u1 + eta * eta, rb2 = u2 * u2 + eta * eta;
  const double alongT = (ra2 > 0.0 && rb2 > 0.0) ? 0.5 * std::log(ra2 / rb2) : 0.0;
  if (onSegment) {
    out.gradient = alongT * t + kPi * *selfNormal;
    return out;
  }
  const double alongN = std::abs(eta) > tiny ? std::atan(u2 / eta) - std::atan(u1 / eta) : 0.0;
  out.gradient = alongT * t + alongN * nl;
  return out;
}

// 4-point Gauss-Legendre on [0, 1].
constexpr std::array<double, 4> kGaussNode{0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                                           0.9305681557970263};
constexpr std::array<double, 4> kGaussWeight{0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
                                             0.1739274225687269};

struct Influence {
  Complex potential = 0.0;
  Complex dy = 0.0, dz = 0.0;
};

// int over the segment A-B of G = ln r1 + ln r2 + Gw at the field point P.
// `selfNormal`: P is this segment's midpoint, on the side of that normal.
Influence segmentInfluence(const Eigen::Vector2d& P, const Eigen::Vector2d& A, const Eigen::Vector2d& B,
                           const Eigen::Vector2d* selfNormal, double nu) {
  Influence f;
  const LogIntegral direct = logSegmentIntegral(P, A, B, selfNormal);
  const Eigen::Vector2d Ai(A.x(), -A.y()), Bi(B.x(), -B.y());
  // A lid panel (on z = 0) is its own image.
  const bool imageOnSegment = selfNormal != nullptr && std::abs(A.y()) + std::abs(B.y()) == 0.0;
  const LogIntegral image = logSegmentIntegral(P, Ai, Bi, imageOnSegment ? selfNormal : nullptr);
  f.potential = direct.value + image.value;
  f.dy = direct.gradient.x() + image.gradient.x();
  f.dz = direct.gradient.y() + image.gradient.y();
  // Gw is smooth on the scale of the panel: one midpoint sample when P is more than 4 panel lengths
  // away, two Gauss points within 4, four within 1.5 (relative error below 1e-4 for the first two
  // rules at those distances: the integrand's derivatives scale as (L / d)^n).
  const double L = (B - A).norm();
  const double d = (P - 0.5 * (A + B)).norm();
  auto add = [&](double s, double weight) {
    const Eigen::Vector2d Q = A + s * (B - A);
    const GreenValue w = regularWaveGreenFunction(P.x(), P.y(), Q.x(), Q.y(), nu);
    f.potential += weight * L * w.value;
    f.dy += weight * L * w.dy;
    f.dz += weight * L * w.dz;
  };
  if (d > 4.0 * L) {
    add(0.5, 1.0);
  } else if (d > 1.5 * L) {
    add(0.2113248654051871, 0.5);
    add(0.7886751345948129, 0.5);
  } else {
    for (std::size_t g = 0; g < kGaussNode.size(); ++g) add(kGaussNode[g], kGaussWeight[g]);
  }
  return f;
}

struct Source {
  Eigen::Vector2d a, b;
};

} // namespace

SectionRadiation solveCloseFitSection(const SectionContour& section, double omega, const CloseFitOptions& o) {
  require(std::isfinite(omega) && omega > 0.0,
          "close-fit section: frequency " + std::to_string(omega) + " rad/s must be > 0");
  require(section.immersed(),
          "close-fit section at x = " + std::to_string(section.x) + " m has no immersed panels");
  const double nu = omega * omega / o.gravity;
  const auto& panels = section.panels;
  const int nb = static_cast<int>(panels.size());

  // Sources: the body panels, then the lid panels on the interior waterline.
  std::vector<Source> sources;
  for (const auto& p : panels) sources.push_back({p.start, p.end});
  int nl = 0;
  if (o.irregularFrequencyLid && section.halfBreadth > 0.0) {
    double girth = 0.0;
    for (const auto& p : panels) girth += p.length();
    nl = std::max(2, static_cast<int>(std::lround(section.halfBreadth / (girth / nb))));
    for (int l = 0; l < nl; ++l)
      sources.push_back({{section.halfBreadth * l / nl, 0.0}, {section.halfBreadth * (l + 1) / nl, 0.0}});
  }
  const int n = nb + nl;

  // Rows: body midpoints (dphi/dn on the fluid side), lid midpoints (dphi/dz on the interior side,
  // below the lid). Even (heave) and odd (sway, roll) parity in one pass: the influence of panel j
  // plus or minus that of its mirror.
  const Eigen::Vector2d up(0.0, 1.0), down(0.0, -1.0);
  Eigen::MatrixXcd even(n, n), odd(n, n), potEven(nb, n), potOdd(nb, n);
  for (int i = 0; i < n; ++i) {
    const bool body = i < nb;
    const Source& row = sources[static_cast<std::size_t>(i)];
    const Eigen::Vector2d P = 0.5 * (row.a + row.b);
    const Eigen::Vector2d& nrm = body ? panels[static_cast<std::size_t>(i)].normal : up;
    const Eigen::Vector2d& side = body ? nrm : down;
    for (int j = 0; j < n; ++j) {
      const Source& s = sources[static_cast<std::size_t>(j)];
      const Influence direct = segmentInfluence(P, s.a, s.b, i == j ? &side : nullptr, nu);
      const Influence mirror = segmentInfluence(P, {-s.a.x(), s.a.y()}, {-s.b.x(), s.b.y()}, nullptr, nu);
      const Complex dn = direct.dy * nrm.x() + direct.dz * nrm.y();
      const Complex mn = mirror.dy * nrm.x() + mirror.dz * nrm.y();
      even(i, j) = dn + mn;
      odd(i, j) = dn - mn;
      if (body) {
        potEven(i, j) = direct.potential + mirror.potential;
        potOdd(i, j) = direct.potential - mirror.potential;
      }
    }
  }

  Eigen::MatrixXcd rhsOdd = Eigen::MatrixXcd::Zero(n, 2);
  Eigen::VectorXcd rhsEven = Eigen::VectorXcd::Zero(n);
  for (int i = 0; i < nb; ++i) {
    const auto& p = panels[static_cast<std::size_t>(i)];
    const Eigen::Vector2d m = p.midpoint();
    const double zBody = m.y() + section.waterlineZ;
    rhsOdd(i, 0) = p.normal.x();
    rhsEven(i) = p.normal.y();
    rhsOdd(i, 1) = m.x() * p.normal.y() - zBody * p.normal.x();
  }
  const Eigen::PartialPivLU<Eigen::MatrixXcd> luEven(even), luOdd(odd);
  const Eigen::VectorXcd sigmaEven = luEven.solve(rhsEven);
  const Eigen::MatrixXcd sigmaOdd = luOdd.solve(rhsOdd);
  require(sigmaEven.allFinite() && sigmaOdd.allFinite(),
          "close-fit section at x = " + std::to_string(section.x) +
              " m: singular source system at w = " + std::to_string(omega) + " rad/s");

  SectionRadiation out;
  out.omega = omega;
  out.potential.resize(nb, 3);
  out.potential.col(1) = potEven * sigmaEven;
  out.potential.col(0) = potOdd * sigmaOdd.col(0);
  out.potential.col(2) = potOdd * sigmaOdd.col(1);

  // c_km = int phi_m n_k dl over both halves (twice the port half: the integrand is even).
  Eigen::Matrix3cd c = Eigen::Matrix3cd::Zero();
  for (int i = 0; i < nb; ++i) {
    const auto& p = panels[static_cast<std::size_t>(i)];
    const double L = p.length();
    const Eigen::Vector2d m = p.midpoint();
    const double nk[3] = {p.normal.x(), p.normal.y(),
                          m.x() * p.normal.y() - (m.y() + section.waterlineZ) * p.normal.x()};
    for (int k = 0; k < 3; ++k)
      for (int mode = 0; mode < 3; ++mode) c(k, mode) += 2.0 * out.potential(i, mode) * nk[k] * L;
  }
  // Heave does not couple with the antisymmetric modes; drop the round-off.
  c(1, 0) = c(0, 1) = c(1, 2) = c(2, 1) = 0.0;
  out.addedMass = -o.density * c.real();
  out.damping = o.density * omega * c.imag();
  return out;
}

} // namespace hullwave::seakeeping
