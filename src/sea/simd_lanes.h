// The SIMD primitives the two phasor kernels share (sea/phasor_series.cc,
// sea/wave_kinematics_tracker.cc): blocks of four components processed as 2 doubles (SSE2, every
// x86-64) or 4 (AVX2), with the same per-lane operations in the same order (no fused
// multiply-add), so that both widths give the same bits.
#pragma once

#include <stdexcept>
#include <string>

namespace ahcsim::simd {

// GCC/Clang vector extensions.
using V2 = double __attribute__((vector_size(16)));
using V4 = double __attribute__((vector_size(32)));
constexpr int kLanes = 4;  // components per block; partial sums per sum

template <class V>
constexpr int kWidth = static_cast<int>(sizeof(V) / sizeof(double));

// Out-parameter, not a return value: a 32-byte vector returned from a function compiled
// without AVX would change the ABI (-Wpsabi).
template <class V>
[[gnu::always_inline]] inline void Load(V& v, const double* p) {
  __builtin_memcpy(&v, p, sizeof v);
}

template <class V>
[[gnu::always_inline]] inline void Store(double* p, const V& v) {
  __builtin_memcpy(p, &v, sizeof v);
}

// The four partial sums of a quantity, added in one fixed order for both widths.
template <class V>
[[gnu::always_inline]] inline double Total(const V (&parts)[kLanes / kWidth<V>]) {
  double lanes[kLanes];
  __builtin_memcpy(lanes, parts, sizeof lanes);
  return (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]);
}

inline bool CpuHasAvx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}

// A kernel choice {kAuto, kSse2, kAvx2} => whether to run the AVX2 kernel; kAvx2 on a CPU
// without it throws std::invalid_argument "<owner>: this CPU has no AVX2".
template <class Kernel>
bool UseAvx2(Kernel kernel, const char* owner) {
  const bool avx2 = CpuHasAvx2();
  if (kernel == Kernel::kAvx2 && !avx2)
    throw std::invalid_argument(std::string(owner) + ": this CPU has no AVX2");
  return kernel == Kernel::kAvx2 || (kernel == Kernel::kAuto && avx2);
}

}  // namespace ahcsim::simd
