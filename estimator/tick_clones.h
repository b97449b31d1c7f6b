// FORCESIM_TICK_CLONES marks a function the estimator runs every tick. GCC on x86-64 Linux then
// compiles it twice, for the x86-64 baseline and for x86-64-v3 (AVX2, FMA), and the loader picks
// the one the processor runs (function multi-versioning: GCC manual, "Common Function Attributes",
// target_clones). Eigen's own vectorisation and the data layout stay the baseline's in both, so
// the clones share one ABI. With FMA the results differ from the baseline's in the last bits
// (fused multiply-adds round once instead of twice).
#pragma once

// Off with -DFORCESIM_PORTABLE_MATH=ON (CMake), for results that do not depend on the processor.
#if defined(__x86_64__) && defined(__linux__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 11 && \
    !defined(FORCESIM_PORTABLE_MATH)
#define FORCESIM_TICK_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
// A function compiled for x86-64-v3 only, for code that picks its vector width itself: call it
// only when TickRunsX86_64V3().
#define FORCESIM_TICK_X86_64_V3 __attribute__((target("arch=x86-64-v3")))
inline bool TickRunsX86_64V3() { return __builtin_cpu_supports("x86-64-v3"); }
#else
#define FORCESIM_TICK_CLONES
#define FORCESIM_TICK_X86_64_V3
inline bool TickRunsX86_64V3() { return false; }
#endif

// A step of a FORCESIM_TICK_CLONES function, written apart to be read apart: inlined into each
// clone, so that every clone compiles it for its own instruction set (as the function's own code).
#if defined(__GNUC__)
#define FORCESIM_TICK_STEP inline __attribute__((always_inline))
#else
#define FORCESIM_TICK_STEP inline
#endif
