#pragma once
// IMP_AVX2_CLONES: compile a function twice, for AVX2 and for any x86-64, and pick
// one when the program loads. Only GCC builds it: Clang cannot link clones of member
// functions, and the sanitizer build has no use for the speed.

#if defined(__GNUC__) && !defined(__clang__) && !defined(IMP_SANITIZED)
#define IMP_AVX2_CLONES [[gnu::target_clones("avx2", "default")]]
#else
#define IMP_AVX2_CLONES
#endif

// A lane loop called from a cloned evaluator: always inlined, since a clone re-targets
// only the code inlined into it, and a loop left out of line would run as SSE2.
#define IMP_LANE_LOOP [[gnu::always_inline]] inline
