#pragma once
// Run-time dispatch of the fast schedule's AVX2 code paths (issue 11). The project builds for
// x86-64-v2 (SSE4.2); functions marked HF_TARGET_AVX2 are compiled for AVX2 as well and run only
// when the CPU has it. Every such path computes exactly what its SSE / scalar twin computes, lane
// for lane, with the same IEEE operations in the same order (no FMA: the target adds AVX2 only,
// and -ffp-contract=off forbids contraction), so one binary gives identical results on v2 and v3
// machines; the tests run both paths and compare them bit for bit. One exception, marked
// HF_TARGET_AVX2_FMA: exp_neg_exact_fma contracts its double-precision exp into FMAs, yet returns
// what the others return, the C library's float, because its result never depends on that
// double's last bits (exp_neg_exact.hpp says why).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(HF_NO_AVX2_PATHS)
#define HF_HAVE_AVX2_PATHS 1
#define HF_TARGET_AVX2 __attribute__((target("avx2")))
#define HF_TARGET_AVX2_FMA __attribute__((target("avx2,fma")))
#else
#define HF_HAVE_AVX2_PATHS 0
#define HF_TARGET_AVX2
#define HF_TARGET_AVX2_FMA
#endif

namespace hf::fast {

/// Whether the AVX2 paths run: the CPU has AVX2, HF_SIMD=sse (environment) does not forbid them,
/// and set_avx2_allowed(false) was not called.
bool use_avx2();
/// Allows or forbids the AVX2 paths in this process (tests compare both); the CPU must still have
/// AVX2 for them to run. Not thread-safe against kernels running at the same time.
void set_avx2_allowed(bool allowed);
/// Whether this CPU can run the AVX2 paths at all.
bool cpu_has_avx2();
/// Whether this CPU has FMA3 besides AVX2 (every AVX2 CPU from Intel and AMD so far does).
bool cpu_has_fma();

}  // namespace hf::fast
