#pragma once
// FLUTTERLAB_VECTOR_CLONES before a hot loop's function compiles it twice, for AVX2 and for the
// baseline x86-64, and picks one when the program starts (GCC's target_clones, glibc's ifunc).
// AVX2 alone (no FMA) widens the vectorised loops from 2 to 4 doubles without changing a single
// operation, so both clones give the same bits and a build runs on any x86-64 processor.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(FLUTTERLAB_NO_VECTOR_CLONES)
#define FLUTTERLAB_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define FLUTTERLAB_VECTOR_CLONES
#endif

// FLUTTERLAB_IVDEP before a loop: its iterations carry no dependence through memory (GCC's ivdep;
// other compilers get no hint, and the bits are the same either way).
#if defined(__GNUC__) && !defined(__clang__)
#define FLUTTERLAB_IVDEP _Pragma("GCC ivdep")
#else
#define FLUTTERLAB_IVDEP
#endif
