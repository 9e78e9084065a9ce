// Differential test: our ap_int / ap_uint against SystemC's sc_signed / sc_unsigned (exact
// arbitrary-precision integers, truncated on assignment): + - * / % & | ^ << >> += *= and the
// comparisons of random operands of 64 random width / signedness pairs (W 1..64, and up to 127
// for eight of them), each result assigned into a third random type, bit for bit. Fixed seeds.
// As in the fixed-point test only our side is compiled per type.
#include <type_traits>
#include <utility>
#include <vector>

#include "systemc_diff.hpp"

// libsystemc defines main() calling sc_main(); gtest_main's main() is the one linked (it comes
// first), and this definition only resolves the library's reference to sc_main.
int sc_main(int, char**) { return 0; }

namespace {

using namespace hf_test_sc;

constexpr int kIntCases = 64;
constexpr int kIntNarrow = 56;
template <int K>
struct IntCase {
  static constexpr uint64_t h = splitmix(uint64_t(K) * 104729u + 17u);
  static constexpr bool wide = K >= kIntNarrow;
  static constexpr int w1 = wide ? 65 + int(h % 63) : 1 + int(h % 64);
  static constexpr int w2 = wide ? 1 + int((h >> 8) % 12) : 1 + int((h >> 8) % 64);
  static constexpr int wt = 1 + int((h >> 16) % (wide ? 127 : 64));
  static constexpr bool s1 = ((h >> 24) & 1u) != 0, s2 = ((h >> 25) & 1u) != 0, st = ((h >> 26) & 1u) != 0;
};

enum IntOp { kMul, kAdd, kSub, kAnd, kOr, kXor, kDiv, kMod, kShl, kShr, kAddAssign, kMulAssign, kLt, kEq, kGe, kNumOps };
const char* const kOpNames[kNumOps] = {"*", "+", "-", "&", "|", "^", "/", "%", "<<", ">>", "+=", "*=", "<", "==", ">="};

/// Our results for operands a, b (raw bits) and shift sh: each assigned into T except the
/// compound ones (into A) and the comparisons (0 / 1). has_mul is false where A * B would exceed
/// 128 bits.
template <int K>
void ours_int(u128 ra, u128 rb, int sh, u128 out[kNumOps], bool& has_mul) {
  using C = IntCase<K>;
  using A = ap_int_base<C::w1, C::s1>;
  using B = ap_int_base<C::w2, C::s2>;
  using T = ap_int_base<C::wt, C::st>;
  const A a = from_bits<A>(ra);
  const B b = from_bits<B>(rb);
  has_mul = C::w1 + C::w2 <= 128;
  if constexpr (C::w1 + C::w2 <= 128) out[kMul] = bits(T(a * b));
  out[kAdd] = bits(T(a + b));
  out[kSub] = bits(T(a - b));
  out[kAnd] = bits(T(a & b));
  out[kOr] = bits(T(a | b));
  out[kXor] = bits(T(a ^ b));
  if (b.V != 0) {
    out[kDiv] = bits(T(a / b));
    out[kMod] = bits(T(a % b));
  }
  out[kShl] = bits(T(a << sh));
  out[kShr] = bits(T(a >> sh));
  A c = a;
  c += b;
  out[kAddAssign] = bits(c);
  c = a;
  c *= b;
  out[kMulAssign] = bits(c);
  out[kLt] = a < b;
  out[kEq] = a == b;
  out[kGe] = a >= b;
}

struct IntFns {
  int w1, w2, wt;
  bool s1, s2, st;
  void (*ours)(u128, u128, int, u128*, bool&);
};
template <int... K>
std::vector<IntFns> all_int_cases(std::integer_sequence<int, K...>) {
  return {IntFns{IntCase<K>::w1, IntCase<K>::w2, IntCase<K>::wt, IntCase<K>::s1, IntCase<K>::s2, IntCase<K>::st,
                 &ours_int<K>}...};
}

std::string int_name(int w, bool s) { return std::string(s ? "ap_int<" : "ap_uint<") + std::to_string(w) + ">"; }

/// Raw bits as an exact SystemC integer (130 bits hold any 128-bit value of either sign).
sc_dt::sc_signed sc_value(u128 b, int w, bool s) {
  const u128 x = s ? u128(sext(b, w)) : b;  // the value's two's complement in 128 bits
  sc_dt::sc_signed v(130);
  if (s)
    v = sc_dt::int64(i128(x) >> 64);
  else
    v = sc_dt::uint64(x >> 64);
  v <<= 64;
  v += sc_dt::uint64(x);
  return v;
}

/// SystemC's value assigned into a (w, s) integer: the low w bits.
template <class V>
u128 sc_trunc_bits(const V& v, int w, bool s) {
  if (s) {
    sc_dt::sc_signed t(w);
    t = v;
    return sc_bits(t, w);
  }
  sc_dt::sc_unsigned t(w);
  t = v;
  return sc_bits(t, w);
}

TEST(SystemCDiff, IntArithmeticWrapsBitForBit) {
  const std::vector<IntFns> cases = all_int_cases(std::make_integer_sequence<int, kIntCases>());
  Tally tally;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const IntFns& C = cases[k];
    std::mt19937_64 rng(4000 + k);
    for (int n = 0; n < 250; ++n) {
      const u128 a = random_bits(rng, C.w1, C.s1), b = random_bits(rng, C.w2, C.s2);
      const int sh = int(rng() % unsigned(C.w1 + 3));
      const sc_dt::sc_signed va = sc_value(a, C.w1, C.s1), vb = sc_value(b, C.w2, C.s2);
      u128 ours[kNumOps];
      bool has_mul = false;
      C.ours(a, b, sh, ours, has_mul);
      u128 theirs[kNumOps];
      if (has_mul) theirs[kMul] = sc_trunc_bits(va * vb, C.wt, C.st);
      theirs[kAdd] = sc_trunc_bits(va + vb, C.wt, C.st);
      theirs[kSub] = sc_trunc_bits(va - vb, C.wt, C.st);
      theirs[kAnd] = sc_trunc_bits(va & vb, C.wt, C.st);
      theirs[kOr] = sc_trunc_bits(va | vb, C.wt, C.st);
      theirs[kXor] = sc_trunc_bits(va ^ vb, C.wt, C.st);
      if (b != 0) {
        theirs[kDiv] = sc_trunc_bits(va / vb, C.wt, C.st);
        theirs[kMod] = sc_trunc_bits(va % vb, C.wt, C.st);
      }
      // Shifts keep A's type: SystemC's exact shift truncated to A's width, then assigned to T.
      theirs[kShl] = sc_trunc_bits(sc_value(sc_trunc_bits(va << sh, C.w1, C.s1), C.w1, C.s1), C.wt, C.st);
      theirs[kShr] = sc_trunc_bits(va >> sh, C.wt, C.st);
      theirs[kAddAssign] = sc_trunc_bits(va + vb, C.w1, C.s1);
      theirs[kMulAssign] = sc_trunc_bits(va * vb, C.w1, C.s1);
      theirs[kLt] = va < vb;
      theirs[kEq] = va == vb;
      theirs[kGe] = va >= vb;
      const std::string args = "(" + int_name(C.w1, C.s1) + " " + hex(a) + ", " + int_name(C.w2, C.s2) + " " +
                               hex(b) + ", shift " + std::to_string(sh) + ") into " + int_name(C.wt, C.st);
      for (int op = 0; op < kNumOps; ++op) {
        if ((op == kMul && !has_mul) || ((op == kDiv || op == kMod) && b == 0)) continue;
        tally.check(ours[op], theirs[op], std::string(kOpNames[op]) + args);
      }
    }
  }
  std::printf("[ sc diff  ] ap_int vs sc_signed/sc_unsigned: %lld cases\n", tally.cases);
  EXPECT_EQ(tally.failures, 0);
  EXPECT_GT(tally.cases, 200000);
}

}  // namespace
