#pragma once

// What the processor running hillray can do, asked once. The tracer's SIMD paths beyond
// SSE2 (x86-64's baseline) are compiled for their instruction set function by function and
// chosen at run time with this, so one binary runs everywhere and uses what is there.

namespace hillray {

// Whether this processor runs AVX (four doubles to a register). Checked once per process.
inline bool processorHasAvx() {
  static const bool avx = __builtin_cpu_supports("avx");
  return avx;
}

// Whether this processor runs AVX-512 Foundation (eight doubles to a register, mask
// registers); it implies AVX2. Checked once per process.
inline bool processorHasAvx512() {
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  return avx512;
}

}  // namespace hillray
