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

}  // namespace hillray
