// DEM_VECTOR_CLONES: GCC's function clones for the engine's vectorised passes, so that each runs in
// the widest vectors the processor has (one binary for every x86-64). Their files are compiled
// without FP traps assumed, with sqrt not setting errno and without FMA contraction
// (dem/CMakeLists.txt): what vectorising needs, with the bits of scalar code kept.
#ifndef DEM_VECTOR_CLONES_HPP
#define DEM_VECTOR_CLONES_HPP

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define DEM_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define DEM_VECTOR_CLONES
#endif

#endif
