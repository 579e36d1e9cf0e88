// windborne fluid (private): compile hints of the hot row loops (predictor, eddy viscosity, state
// scan, Poisson transforms), each guarded so that another compiler builds the plain loop.
// - WB_FLUID_ROW_KERNEL: compiled for AVX2 and for the baseline x86-64, and the loader picks the
//   version the CPU runs (GCC/Clang function multiversioning). Both do the same IEEE operations,
//   with no fused multiply-add, so results are the same bit for bit on either; other targets get
//   the one baseline version.
// - WB_OMP_SIMD(clauses): `#pragma omp simd clauses` where OpenMP >= 4.0 (201307) is on.
// - WB_IVDEP: the loop's iterations carry no memory dependence (GCC ivdep, Clang assume_safety).
#ifndef WINDBORNE_FLUID_SRC_ROW_KERNEL_H
#define WINDBORNE_FLUID_SRC_ROW_KERNEL_H

#if defined(__x86_64__) && defined(__GNUC__)
#define WB_FLUID_ROW_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define WB_FLUID_ROW_KERNEL
#endif

#define WB_FLUID_PRAGMA(x) _Pragma(#x)
#if defined(_OPENMP) && _OPENMP >= 201307
#define WB_OMP_SIMD(clauses) WB_FLUID_PRAGMA(omp simd clauses)
#else
#define WB_OMP_SIMD(clauses)
#endif

#if defined(__clang__)
#define WB_IVDEP WB_FLUID_PRAGMA(clang loop vectorize(assume_safety))
#elif defined(__GNUC__)
#define WB_IVDEP WB_FLUID_PRAGMA(GCC ivdep)
#else
#define WB_IVDEP
#endif

#endif
