#pragma once
// Four doubles processed together (one AVX2 register) with GCC/Clang vector extensions, and the few
// operations the pair evaluators need, overloaded for double so each evaluator is written once as a
// template on its number type. Explicit lanes, because g++ 12 reports the masked pair loops as
// vectorised under `omp simd` and then emits scalar code for them (checked with objdump; see
// docs/performance_sph.md). In the per-particle loops (sph/core/pair_sums.hpp) lane k of a block sums
// the neighbours j = b + 4m + k and the lanes are added in a fixed order; in the block loops
// (sph/core/block_sums.hpp) a lane is one gatherer. Either way every sum is reproducible whatever
// the thread count. Eight-lane forms for AVX-512 follow below, and eight float lanes (FloatLanes8)
// for physics.pair_arithmetic float.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

// Files that include the kernels for scalar use only (tests) are built without AVX; g++ then warns
// that a function returning Lanes would have another ABI there. All of these are inline and the
// vector forms are only instantiated in coflume_sph, which is built for x86-64-v3.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace coflume::sph {

using Lanes = double __attribute__((vector_size(32)));
// A mask is the type a comparison of two lane vectors has: g++ makes it a vector of long, clang of
// long long; naming it by decltype keeps the any_lane and select overloads exact for both.
using LaneMask = decltype(Lanes{} < Lanes{});
constexpr std::uint32_t kLanes = 4;

inline Lanes lanes_load(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline Lanes lanes_load(const float* p) {
  using Floats = float __attribute__((vector_size(16)));
  Floats v;
  std::memcpy(&v, p, sizeof v);
  return __builtin_convertvector(v, Lanes);
}
inline Lanes splat(double v) { return Lanes{v, v, v, v}; }

using Floats4 = float __attribute__((vector_size(16)));
using Floats8 = float __attribute__((vector_size(32)));
using FloatMask8 = decltype(Floats8{} < Floats8{});

// Eight floats (one AVX2 register) for the pair arithmetic in single precision
// (physics.pair_arithmetic: float). A class, not a bare vector type, so that its operators take the
// evaluators' double scalars and constants and round them to float: the kernels, viscosities and
// delta-SPH (templates on their number type) and the block loops compile for it unchanged. Positions
// stay double: the loops form r_ab in double and round the difference (PositionLanes below).
struct FloatLanes8 {
  Floats8 v{};
  FloatLanes8() = default;
  explicit FloatLanes8(Floats8 raw) : v(raw) {}
  float operator[](std::uint32_t k) const { return v[k]; }
};
#define COFLUME_FLOAT_LANES_OP(op)                                                                   \
  inline FloatLanes8 operator op(FloatLanes8 a, FloatLanes8 b) { return FloatLanes8(a.v op b.v); }  \
  inline FloatLanes8 operator op(FloatLanes8 a, double b) { return FloatLanes8(a.v op static_cast<float>(b)); } \
  inline FloatLanes8 operator op(double a, FloatLanes8 b) { return FloatLanes8(static_cast<float>(a) op b.v); } \
  inline FloatLanes8& operator op##=(FloatLanes8& a, FloatLanes8 b) { a.v = a.v op b.v; return a; }
COFLUME_FLOAT_LANES_OP(+)
COFLUME_FLOAT_LANES_OP(-)
COFLUME_FLOAT_LANES_OP(*)
COFLUME_FLOAT_LANES_OP(/)
#undef COFLUME_FLOAT_LANES_OP
inline FloatLanes8 operator-(FloatLanes8 a) { return FloatLanes8(-a.v); }
inline FloatMask8 operator<(FloatLanes8 a, double b) { return a.v < static_cast<float>(b); }

// The same for any lane type V (the block loops, sph/core/block_sums.hpp, are written once for any
// width and precision).
template <class V>
inline constexpr std::uint32_t kLaneCount = sizeof(V) / sizeof(double);
template <>
inline constexpr std::uint32_t kLaneCount<FloatLanes8> = 8;
template <class V>
inline V splat_of(double v) { return V{} + v; }
template <class V>
inline V lanes_from(const double* p) {
  if constexpr (std::is_same_v<V, FloatLanes8>) {
    double __attribute__((vector_size(64))) d;
    std::memcpy(&d, p, sizeof d);
    return FloatLanes8(__builtin_convertvector(d, Floats8));
  } else {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
}
template <class V>
inline V lanes_from(const float* p) {
  if constexpr (std::is_same_v<V, FloatLanes8>) {
    FloatLanes8 v;
    std::memcpy(&v.v, p, sizeof v.v);
    return v;
  } else if constexpr (sizeof(V) == sizeof(Floats4) * 2) {
    Floats4 v;
    std::memcpy(&v, p, sizeof v);
    return __builtin_convertvector(v, V);
  } else {
    Floats8 v;
    std::memcpy(&v, p, sizeof v);
    return __builtin_convertvector(v, V);
  }
}
inline double lanes_sum(Lanes v) { return (v[0] + v[1]) + (v[2] + v[3]); }
inline double lanes_max(Lanes v) {
  const double a = v[0] > v[1] ? v[0] : v[1], b = v[2] > v[3] ? v[2] : v[3];
  return a > b ? a : b;
}

inline double sqrt_of(double v) { return std::sqrt(v); }
inline Lanes sqrt_of(Lanes v) {
#if defined(__AVX__)
  return __builtin_ia32_sqrtpd256(v);
#else
  return Lanes{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
#endif
}
inline double abs_of(double v) { return std::abs(v); }
inline Lanes abs_of(Lanes v) { return v < 0.0 ? -v : v; }
inline double max_of(double a, double b) { return a > b ? a : b; }
inline Lanes max_of(Lanes a, Lanes b) { return a > b ? a : b; }
inline double select(bool c, double a, double b) { return c ? a : b; }
// Whether any lane of a comparison is true (the block loops skip a candidate no lane reaches).
inline bool any_lane(LaneMask c) {
#if defined(__AVX__)
  return __builtin_ia32_movmskpd256((Lanes)c) != 0;
#else
  return ((c[0] | c[1]) | (c[2] | c[3])) != 0;
#endif
}
inline Lanes select(LaneMask c, Lanes a, Lanes b) { return c ? a : b; }

// In the float lanes the square root and the reciprocal come from the hardware estimates (12 bits)
// refined by one Newton step, to about two float ulps: a pipelined multiply-add chain instead of the
// divider, which sqrt and division share and which limits the loop otherwise. The estimates are the
// CPU's (Intel and AMD differ in their last bits), so float runs are reproducible on one kind of CPU.
inline FloatLanes8 sqrt_of(FloatLanes8 v) {
#if defined(__AVX__)
  const Floats8 y = __builtin_ia32_rsqrtps256(v.v);   // ~1/sqrt(v); inf at 0
  const Floats8 r = v.v * (y * (1.5f - 0.5f * v.v * y * y));
  return FloatLanes8(v.v > 0.0f ? r : Floats8{});       // sqrt(0) = 0, not 0 * inf
#else
  FloatLanes8 r;
  for (std::uint32_t k = 0; k < 8; ++k) r.v[k] = std::sqrt(v.v[k]);
  return r;
#endif
}
// 1/v for the pair loops' one shared division (exact for double lanes).
template <class V>
inline V reciprocal_of(V v) { return 1.0 / v; }
inline FloatLanes8 reciprocal_of(FloatLanes8 v) {
#if defined(__AVX__)
  const Floats8 y = __builtin_ia32_rcpps256(v.v);
  return FloatLanes8(y * (2.0f - v.v * y));
#else
  return 1.0 / v;
#endif
}
inline FloatLanes8 abs_of(FloatLanes8 v) { return FloatLanes8(v.v < 0.0f ? -v.v : v.v); }
inline FloatLanes8 max_of(FloatLanes8 a, FloatLanes8 b) { return FloatLanes8(a.v > b.v ? a.v : b.v); }
inline FloatLanes8 select(FloatMask8 c, FloatLanes8 a, FloatLanes8 b) { return FloatLanes8(c ? a.v : b.v); }
inline bool any_lane(FloatMask8 c) {
#if defined(__AVX__)
  return __builtin_ia32_movmskps256((Floats8)c) != 0;
#else
  std::int32_t any = 0;
  for (std::uint32_t k = 0; k < 8; ++k) any |= c[k];
  return any != 0;
#endif
}

// Eight doubles (one AVX-512 register), for the block loops where the CPU has AVX-512
// (sph/core/rate_evaluation.cpp picks at run time). These helpers need only AVX; inlined into a
// function built for AVX-512 they become single 512-bit instructions.
using Lanes8 = double __attribute__((vector_size(64)));
using LaneMask8 = decltype(Lanes8{} < Lanes8{});
// Element by element: inlined into a function built for AVX-512, g++ turns it into one vsqrtpd zmm
// (a builtin would need the AVX-512 target here, and then would not inline into the templates).
inline Lanes8 sqrt_of(Lanes8 v) {
  return Lanes8{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3]),
                std::sqrt(v[4]), std::sqrt(v[5]), std::sqrt(v[6]), std::sqrt(v[7])};
}
inline Lanes8 abs_of(Lanes8 v) { return v < 0.0 ? -v : v; }
inline Lanes8 max_of(Lanes8 a, Lanes8 b) { return a > b ? a : b; }
inline Lanes8 select(LaneMask8 c, Lanes8 a, Lanes8 b) { return c ? a : b; }
inline bool any_lane(LaneMask8 c) {
  LaneMask lo, hi;
  std::memcpy(&lo, &c, sizeof lo);
  std::memcpy(&hi, reinterpret_cast<const char*>(&c) + sizeof lo, sizeof hi);
  return any_lane(lo | hi);
}

// The gatherers' positions: in double for every lane type (runs are long, positions must not round),
// and r_ab = r_a - r_b rounded to the lane type only after the difference (narrow_to).
template <class V>
struct PositionLanesOf {
  using type = V;
};
template <>
struct PositionLanesOf<FloatLanes8> {
  using type = Lanes8;   // two AVX2 registers; g++ splits the 512-bit operations
};
template <class V>
using PositionLanes = typename PositionLanesOf<V>::type;
template <class V, class P>
inline V narrow_to(P p) {
  if constexpr (std::is_same_v<V, P>) {
    return p;
  } else {
    return V(__builtin_convertvector(p, Floats8));
  }
}

}  // namespace coflume::sph

#pragma GCC diagnostic pop
