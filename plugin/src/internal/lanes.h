// Lanes: the arithmetic of one vehicle (double) or of four side by side (Pack4), so that one
// source of the substep (substep.h) serves the single-vehicle action and the fleet.
//
// Pack4 is a GCC/Clang vector of four doubles. Compiled for AVX it is one 256-bit register, for
// baseline x86-64 a pair of SSE2 registers. Every operation here is an IEEE operation applied
// lane by lane (add, multiply, divide, square root, compare, select by bit mask), so a lane of
// Pack4 computes exactly what double computes, bit for bit, as long as the compiler does not
// contract a·b + c into a fused multiply-add: the project builds in ISO C++ mode, where GCC's
// -ffp-contract defaults to off, and the AVX translation unit is built without FMA.
//
// The types are shared; the operations, and every function templated on a lane type (substep.h),
// have internal linkage: each translation unit that includes them (the action, the fleet at
// baseline, the fleet for AVX) has its own copy compiled for its own instruction set, and the
// linker can never mix them up (a Pack4 returned in a YMM register by one copy and read from
// memory by another). For the same reason GCC's -Wpsabi note (a Pack4 passed by value has
// another ABI with AVX than without) does not apply, and the build turns it off.
#pragma once

#include <cmath>
#include <cstdint>

namespace avalon::internal {

typedef double Pack4 __attribute__((vector_size(32)));
typedef std::int64_t Mask4 __attribute__((vector_size(32)));

/// Lanes of a lane type: one for double, four for Pack4; Mask holds a truth value per lane.
template <class T>
struct LaneInfo;
template <>
struct LaneInfo<double> {
  static constexpr int kWidth = 1;
  using Mask = bool;
};
template <>
struct LaneInfo<Pack4> {
  static constexpr int kWidth = 4;
  using Mask = Mask4;
};

// The operations (internal linkage: see above).
namespace {

template <class T>
T Splat(double x);
template <>
inline double Splat<double>(double x) {
  return x;
}
template <>
inline Pack4 Splat<Pack4>(double x) {
  return Pack4{x, x, x, x};
}

inline double GetLane(const double& x, int) { return x; }
inline double GetLane(const Pack4& x, int i) { return x[i]; }
inline void SetLane(double* x, int, double value) { *x = value; }
inline void SetLane(Pack4* x, int i, double value) { (*x)[i] = value; }
inline bool GetLane(bool m, int) { return m; }
inline bool GetLane(const Mask4& m, int i) { return m[i] != 0; }

inline bool All(bool m) { return m; }
inline bool All(const Mask4& m) { return (m[0] & m[1] & m[2] & m[3]) != 0; }
inline bool Any(bool m) { return m; }
inline bool Any(const Mask4& m) { return (m[0] | m[1] | m[2] | m[3]) != 0; }
inline bool And(bool a, bool b) { return a && b; }
inline Mask4 And(const Mask4& a, const Mask4& b) { return a & b; }

inline bool Greater(double a, double b) { return a > b; }
inline Mask4 Greater(const Pack4& a, const Pack4& b) { return a > b; }
inline bool Less(double a, double b) { return a < b; }
inline Mask4 Less(const Pack4& a, const Pack4& b) { return a < b; }
inline bool GreaterEqual(double a, double b) { return a >= b; }
inline Mask4 GreaterEqual(const Pack4& a, const Pack4& b) { return a >= b; }
inline bool LessEqual(double a, double b) { return a <= b; }
inline Mask4 LessEqual(const Pack4& a, const Pack4& b) { return a <= b; }

inline double Select(bool m, double a, double b) { return m ? a : b; }
inline Pack4 Select(const Mask4& m, const Pack4& a, const Pack4& b) {
  return Pack4((m & Mask4(a)) | (~m & Mask4(b)));
}

inline double Abs(double x) { return __builtin_fabs(x); }
inline Pack4 Abs(const Pack4& x) {
  constexpr std::int64_t kMagnitude = INT64_MAX;  // every bit but the sign
  return Pack4(Mask4(x) & kMagnitude);
}

inline double Sqrt(double x) { return __builtin_sqrt(x); }
inline Pack4 Sqrt(const Pack4& x) {
  return Pack4{__builtin_sqrt(x[0]), __builtin_sqrt(x[1]), __builtin_sqrt(x[2]),
               __builtin_sqrt(x[3])};
}

// x − x is 0 for a finite x and NaN for ±inf or NaN, and NaN == NaN is false.
inline bool IsFinite(double x) { return x - x == x - x; }
inline Mask4 IsFinite(const Pack4& x) {
  const Pack4 zero = x - x;
  return zero == zero;
}

}  // namespace
}  // namespace avalon::internal
