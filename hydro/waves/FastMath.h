// SPDX-License-Identifier: MIT
#pragma once
// Vectorisable cos, sin and exp for the wave field's batch path (WaveField.cpp).
//
// Why not std::cos: glibc's cos is a scalar call; GCC cannot vectorise a loop that calls it. These
// are branch-free polynomials written only with +, -, *, compares and bit casts, so GCC vectorises
// the loops that call them at -O2/-O3 with plain SSE2 (the x86-64 baseline) and, in the AVX2 clone
// of the kernel (see WaveField.cpp), with 256-bit registers. Only IEEE-exact basic operations are
// used, so vector widths do not change results.
//
// Fused multiply-add: each function takes a policy `Fma`. With Fma = false (the default) every
// product and sum is rounded separately: the x86-64 baseline clone and any build give the same
// bits. With Fma = true the multiply-adds of the reductions and the Horner steps are fused
// (__builtin_fma, one rounding each: the error bounds below hold a fortiori), which the AVX2+FMA
// and AVX-512 clones of the kernel use; those two clones agree with each other bit for bit and
// differ from the baseline by float/double rounding only (see WaveField.h for the determinism
// contract). Without an FMA unit, __builtin_fma is a correctly rounded library call: the tests use
// it to check the fused variant's accuracy on any machine.
//
// Method (Cody & Waite 1980, "Software Manual for the Elementary Functions", ch. 8 and 6):
// - cos x: n = nearest integer to x/pi, r = x - n pi (pi split in two parts so that n*piHigh is
//   exact), cos x = (-1)^n cos r with |r| <= pi/2 and a Taylor polynomial in r^2.
// - exp x: n = nearest integer to x/ln 2, r = x - n ln 2 (|r| <= ln 2 / 2), exp x = 2^n exp r.
// The nearest integer is found with the "magic number" 1.5 * 2^52 (1.5 * 2^23 for float): adding
// it rounds to an integer in the default rounding mode, and its low mantissa bits hold n.
//
// Accuracy (measured in tests/hydro/waves/FastMathTest.cpp against std::cos / std::exp):
//   double: |cos, sin error| <= 5e-15 absolute for |x| <= 1e4 rad; exp relative error <= 1e-14.
//   float:  |cos error| <= 5e-7 absolute for |x| <= 1e3 rad (float argument); exp <= 5e-7 relative.
// exp is clamped to the normal range (x in [-708, 709] for double, [-87, 88] for float).
#include <bit>
#include <cstdint>

// Forced inlining: the kernel's clones (WaveField.cpp) are compiled for other instruction sets than
// these functions' own default target, and __builtin_fma becomes an FMA instruction only once it
// is inlined into a clone that has one (out of line it would be a library call).
#if defined(__GNUC__) || defined(__clang__)
#define HULLWAVE_FASTMATH_INLINE inline __attribute__((always_inline))
#else
#define HULLWAVE_FASTMATH_INLINE inline
#endif

namespace hullwave::fastmath {

namespace detail {
// std::bit_cast, forced inline. std::bit_cast itself is an ordinary function: GCC does not inline
// it into a file compiled with other optimisation options (WaveField.cpp and
// DecompositionTransferTable.cpp are compiled without trapping math), and a call in the loop
// stops it from vectorising.
template <class To, class From> HULLWAVE_FASTMATH_INLINE To bitCast(const From& from) {
  static_assert(sizeof(To) == sizeof(From));
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_bit_cast(To, from);
#else
  return std::bit_cast<To>(from);
#endif
}

template <class T> struct Traits;
template <> struct Traits<double> {
  using Bits = std::uint64_t;
  using SignedBits = std::int64_t;
  static constexpr double kRoundMagic = 6755399441055744.0; // 1.5 * 2^52
  static constexpr int kMantissaBits = 52;
  static constexpr int kExponentBias = 1023;
  static constexpr double kExpMin = -708.0, kExpMax = 709.0;
  // pi = kPiHigh + kPiLow; kPiHigh has 32 significant bits, so n * kPiHigh is exact for |n| < 2^21.
  static constexpr double kPiHigh = 3.1415926534682512;
  static constexpr double kPiLow = 1.2154201013012384e-10;
  static constexpr double kLn2High = 0.693147180369123816490; // 32 significant bits
  static constexpr double kLn2Low = 1.90821492927058770002e-10;
};
template <> struct Traits<float> {
  using Bits = std::uint32_t;
  using SignedBits = std::int32_t;
  static constexpr float kRoundMagic = 12582912.0f; // 1.5 * 2^23
  static constexpr int kMantissaBits = 23;
  static constexpr int kExponentBias = 127;
  static constexpr float kExpMin = -87.0f, kExpMax = 88.0f;
  static constexpr float kPiHigh = 3.140625f; // 8 significant bits: n * kPiHigh exact for |n| < 2^15
  static constexpr float kPiLow = 9.67653589793e-4f;
  static constexpr float kLn2High = 0.693359375f;
  static constexpr float kLn2Low = -2.12194440e-4f;
};
} // namespace detail

namespace detail {
/// a * b + c, fused (one rounding) when Fma, else two roundings.
template <bool Fma, class T> HULLWAVE_FASTMATH_INLINE T madd(T a, T b, T c) {
  if constexpr (Fma) {
    if constexpr (sizeof(T) == 8)
      return __builtin_fma(a, b, c);
    else
      return __builtin_fmaf(a, b, c);
  } else {
    return a * b + c;
  }
}

/// cos r for |r| <= pi/2 (Taylor polynomial in r^2).
template <class T, bool Fma = false> HULLWAVE_FASTMATH_INLINE T cosPolynomial(T r) {
  const T r2 = r * r;
  T c;
  if constexpr (sizeof(T) == 8) {
    // Taylor series of cos to r^18: truncation error (pi/2)^20 / 20! = 3.5e-15 at the interval end.
    c = -T(1.5619206968586226462e-16);                   // -1/18!
    c = madd<Fma>(c, r2, T(4.7794773323873852974e-14));  // 1/16!
    c = madd<Fma>(c, r2, -T(1.1470745597729724714e-11)); // 1/14!
    c = madd<Fma>(c, r2, T(2.0876756987868098979e-9));   // 1/12!
    c = madd<Fma>(c, r2, -T(2.7557319223985890653e-7));  // 1/10!
    c = madd<Fma>(c, r2, T(2.4801587301587301587e-5));   // 1/8!
    c = madd<Fma>(c, r2, -T(1.3888888888888888889e-3));  // 1/6!
    c = madd<Fma>(c, r2, T(4.1666666666666666667e-2));   // 1/4!
    c = madd<Fma>(c, r2, -T(0.5));
    c = madd<Fma>(c, r2, T(1.0));
  } else {
    // Taylor series to r^12: truncation error (pi/2)^14 / 14! = 6e-9, below float's epsilon.
    c = T(2.0876756987868098979e-9);
    c = madd<Fma>(c, r2, -T(2.7557319223985890653e-7));
    c = madd<Fma>(c, r2, T(2.4801587301587301587e-5));
    c = madd<Fma>(c, r2, -T(1.3888888888888888889e-3));
    c = madd<Fma>(c, r2, T(4.1666666666666666667e-2));
    c = madd<Fma>(c, r2, -T(0.5));
    c = madd<Fma>(c, r2, T(1.0));
  }
  return c;
}
} // namespace detail

/// cos x, vectorisable. See the accuracy note at the top of this file.
template <class T, bool Fma = false> HULLWAVE_FASTMATH_INLINE T cos(T x) {
  using Tr = detail::Traits<T>;
  using detail::bitCast;
  using detail::madd;
  const T t = madd<Fma>(x, T(0.318309886183790671537767526745), Tr::kRoundMagic); // x/pi + magic
  const T n = t - Tr::kRoundMagic;
  const T r = madd<Fma>(-n, Tr::kPiLow, madd<Fma>(-n, Tr::kPiHigh, x));
  const T c = detail::cosPolynomial<T, Fma>(r);
  // (-1)^n: the low bit of t's mantissa is the parity of n; move it to the sign bit.
  using Bits = typename Tr::Bits;
  const Bits parity = bitCast<Bits>(t) << (sizeof(T) * 8 - 1);
  return bitCast<T>(bitCast<Bits>(c) ^ parity);
}

/// sin x = (-1)^n cos(x - (n + 1/2) pi), n nearest to x/pi - 1/2: the same reduction and
/// polynomial as cos (subtracting pi/2 from x first would round large arguments).
template <class T, bool Fma = false> HULLWAVE_FASTMATH_INLINE T sin(T x) {
  using Tr = detail::Traits<T>;
  using Bits = typename Tr::Bits;
  using detail::bitCast;
  using detail::madd;
  const T t = madd<Fma>(x, T(0.318309886183790671537767526745), -T(0.5)) + Tr::kRoundMagic;
  const T n = (t - Tr::kRoundMagic) + T(0.5); // n + 1/2 has one more bit: n * kPiHigh stays exact
  const T r = madd<Fma>(-n, Tr::kPiLow, madd<Fma>(-n, Tr::kPiHigh, x));
  const Bits parity = bitCast<Bits>(t) << (sizeof(T) * 8 - 1);
  return bitCast<T>(bitCast<Bits>(detail::cosPolynomial<T, Fma>(r)) ^ parity);
}

/// exp x, vectorisable, clamped to the normal range. exp(0) is exactly 1.
template <class T, bool Fma = false> HULLWAVE_FASTMATH_INLINE T exp(T x) {
  using Tr = detail::Traits<T>;
  using Bits = typename Tr::Bits;
  using SignedBits = typename Tr::SignedBits;
  using detail::bitCast;
  using detail::madd;
  x = x < Tr::kExpMin ? Tr::kExpMin : x;
  x = x > Tr::kExpMax ? Tr::kExpMax : x;
  const T t = madd<Fma>(x, T(1.44269504088896340735992468100), Tr::kRoundMagic); // x / ln 2 + magic
  const T n = t - Tr::kRoundMagic;
  const T r = madd<Fma>(-n, Tr::kLn2Low, madd<Fma>(-n, Tr::kLn2High, x));
  T e;
  if constexpr (sizeof(T) == 8) {
    // Taylor to r^11 on |r| <= ln2/2: truncation error 0.347^12 / 12! = 6e-15.
    e = T(2.5052108385441718775e-8);                  // 1/11!
    e = madd<Fma>(e, r, T(2.7557319223985890653e-7)); // 1/10!
    e = madd<Fma>(e, r, T(2.7557319223985890653e-6)); // 1/9!
    e = madd<Fma>(e, r, T(2.4801587301587301587e-5)); // 1/8!
    e = madd<Fma>(e, r, T(1.9841269841269841270e-4)); // 1/7!
    e = madd<Fma>(e, r, T(1.3888888888888888889e-3)); // 1/6!
    e = madd<Fma>(e, r, T(8.3333333333333333333e-3)); // 1/5!
    e = madd<Fma>(e, r, T(4.1666666666666666667e-2)); // 1/4!
    e = madd<Fma>(e, r, T(1.6666666666666666667e-1)); // 1/3!
    e = madd<Fma>(e, r, T(0.5));
    e = madd<Fma>(e, r, T(1.0));
    e = madd<Fma>(e, r, T(1.0));
  } else {
    // Taylor to r^7: truncation error 0.347^8 / 8! = 5e-9.
    e = T(1.9841269841269841270e-4);
    e = madd<Fma>(e, r, T(1.3888888888888888889e-3));
    e = madd<Fma>(e, r, T(8.3333333333333333333e-3));
    e = madd<Fma>(e, r, T(4.1666666666666666667e-2));
    e = madd<Fma>(e, r, T(1.6666666666666666667e-1));
    e = madd<Fma>(e, r, T(0.5));
    e = madd<Fma>(e, r, T(1.0));
    e = madd<Fma>(e, r, T(1.0));
  }
  // 2^n from its bit pattern: t - magic in integer arithmetic is n.
  const SignedBits ni = static_cast<SignedBits>(bitCast<Bits>(t) - bitCast<Bits>(static_cast<T>(Tr::kRoundMagic)));
  const Bits scaleBits = static_cast<Bits>(ni + Tr::kExponentBias) << Tr::kMantissaBits;
  return e * bitCast<T>(scaleBits);
}

} // namespace hullwave::fastmath
