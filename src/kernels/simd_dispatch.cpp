#include "kernels/simd_dispatch.hpp"

#include <cstdlib>
#include <cstring>

namespace hf::fast {
namespace {

bool env_allows() {
  const char* s = std::getenv("HF_SIMD");
  return !(s && (std::strcmp(s, "sse") == 0 || std::strcmp(s, "sse4") == 0 || std::strcmp(s, "scalar") == 0));
}

bool& allowed() {
  static bool a = env_allows();
  return a;
}

}  // namespace

bool cpu_has_avx2() {
#if HF_HAVE_AVX2_PATHS
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

bool cpu_has_fma() {
#if HF_HAVE_AVX2_PATHS
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
#else
  return false;
#endif
}

bool use_avx2() { return allowed() && cpu_has_avx2(); }

void set_avx2_allowed(bool a) { allowed() = a; }

}  // namespace hf::fast
