#pragma once
// exp(-u) in float, bit for bit what the C library's std::exp(float) returns (the range weight
// ref's bilateral_filter calls), several arguments per instruction: the fast schedule's range
// weight, so that its bilateral_filter equals ref's and the whole fast run follows ref's
// trajectory (docs/kernels.md, "Accuracy against ref").
//
// Why this can equal the library without copying its algorithm: glibc's expf (2.28 on) computes
// exp in double and rounds once to float, its double within 0.002 float ulp (2^-32 relative) of
// exp(x) (its source states 0.502 ulp). Here exp(-u) is computed in double as well, within
// 2^-33.5 (u reduced by ln 2 split in two parts, a degree-7 polynomial interpolating e^r at the
// Chebyshev nodes of |r| <= ln2/2, an exact power of two: exp_neg_detail.hpp), and both ends of y
// (1 -+ 2^-30) are rounded to float: when they round to the same float, so does everything within
// 2^-30 of y, the library's double included (within 2^-32 + 2^-33.5 of y), and that float is the
// library's result. Otherwise (a few % of the arguments: those within 2^-30 of a
// midpoint between two floats) and for NaN the argument goes to std::exp itself. So the result
// is the library's whenever its error stays under 2^-30 relative before the final rounding;
// `ExpNegExact.*` in tests/kernels/preprocess_fast_test.cpp compare it with std::exp over
// millions of arguments, and over every float in [0, 105] with HF_EXP_EXHAUSTIVE=1.

namespace hf::fast {

/// out[k] = std::exp(-u[k]) for k < n, bit for bit. u >= 0 (a range-weight argument) or NaN;
/// u past 105 gives 0 as exp does (exp(-105) < 2^-151). SSE2 two doubles per step; elsewhere
/// (not x86-64) std::exp per element.
void exp_neg_exact(const float* u, float* out, int n);
/// The same, four doubles per step (AVX2): the same results. Call only where use_avx2().
void exp_neg_exact_avx2(const float* u, float* out, int n);
/// The same with the double exp's multiply-adds fused (AVX2 + FMA, about a fifth faster): the same
/// results, since the proof above holds for any double within 2^-33.5 of exp and fusing only
/// drops roundings. Call only where use_avx2() and cpu_has_fma().
void exp_neg_exact_fma(const float* u, float* out, int n);

}  // namespace hf::fast
