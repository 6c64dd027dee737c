#pragma once

// P2P_BATCH_LOOP marks a function whose loops run over MPPI's samples: GCC compiles it for
// the generic x86-64 target and for AVX2 and AVX-512 (whose gathers vectorise the grid reads),
// and the loader picks the widest the CPU has. The build keeps a multiply and an add two
// roundings (-ffp-contract=off, CMakeLists.txt) and reorders no float reduction (no
// -ffast-math), so every CPU computes the same floats bit for bit.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define P2P_BATCH_LOOP __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define P2P_BATCH_LOOP
#endif
