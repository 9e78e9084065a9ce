// The HLS coding rules (tests/support/hls_rules.hpp) hold in every synthesizable source: all of
// src/hw except the C-simulation library, and every src/kernels/*/*_hw.hpp and *_top.{hpp,cpp}. The checker itself is
// tested first on snippets that break each rule.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/hls_rules.hpp"

namespace hf::test {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool has_rule(const std::vector<HlsViolation>& v, const std::string& part) {
  for (const auto& x : v)
    if (x.rule.find(part) != std::string::npos) return true;
  return false;
}

const char* kGood = R"(
#include <hls_stream.h>
template <int MAX>
void copy(hls::stream<int>& in, hls::stream<int>& out, int n) {
copy_loop:
  for (int i = 0; i < n; ++i) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT max=MAX
#pragma HLS PIPELINE II=1
    // clang-format on
    out.write(in.read());  // a comment with std:: and new in it is fine
  }
}
)";

TEST(HlsRulesChecker, AcceptsConformingCode) { EXPECT_TRUE(check_hls_rules(kGood).empty()); }

TEST(HlsRulesChecker, FlagsEachRule) {
  EXPECT_TRUE(has_rule(check_hls_rules("int* f() { return new int[4]; }"), "new"));
  EXPECT_TRUE(has_rule(check_hls_rules("#include <vector>\n"), "STL"));
  EXPECT_TRUE(has_rule(check_hls_rules("float f(float x) { return std::sqrt(x); }"), "std::"));
  EXPECT_TRUE(has_rule(check_hls_rules("void f() { throw 1; }"), "exceptions"));
  EXPECT_TRUE(has_rule(check_hls_rules("int f(int n) { return n ? f(n - 1) : 0; }"), "calls itself"));
  std::string unlabelled = kGood;
  unlabelled.replace(unlabelled.find("copy_loop:"), 10, "          ");
  EXPECT_TRUE(has_rule(check_hls_rules(unlabelled), "label"));
  std::string no_trip = kGood;
  no_trip.replace(no_trip.find("#pragma HLS LOOP_TRIPCOUNT max=MAX"), 34, "");
  EXPECT_TRUE(has_rule(check_hls_rules(no_trip), "TRIPCOUNT"));
  std::string no_pipe = kGood;
  no_pipe.replace(no_pipe.find("#pragma HLS PIPELINE II=1"), 25, "");
  EXPECT_TRUE(has_rule(check_hls_rules(no_pipe), "neither pipelined"));
  std::string ii2 = kGood;
  ii2.replace(ii2.find("II=1"), 4, "II=2");
  EXPECT_TRUE(has_rule(check_hls_rules(ii2), "II=1"));
  std::string unguarded = kGood;
  unguarded.replace(unguarded.find("    // clang-format off"), 23, "");
  EXPECT_TRUE(has_rule(check_hls_rules(unguarded), "clang-format"));
}

std::vector<fs::path> synthesizable_sources() {
  std::vector<fs::path> files;
  const fs::path root = HF_SOURCE_DIR;
  for (const auto& e : fs::recursive_directory_iterator(root / "src/hw")) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), root / "src/hw");
    if (*rel.begin() == "csim") continue;  // the C-simulation library is host code
    if (e.path().extension() == ".hpp" || e.path().extension() == ".cpp") files.push_back(e.path());
  }
  // each kernel's design and its synthesis top (kernels/<kernel>/<kernel>_hw.hpp, _top.hpp, _top.cpp)
  auto ends_with = [](const std::string& s, const std::string& tail) {
    return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
  };
  for (const auto& e : fs::recursive_directory_iterator(root / "src/kernels")) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && (ends_with(name, "_hw.hpp") || ends_with(name, "_top.hpp") || ends_with(name, "_top.cpp")))
      files.push_back(e.path());
  }
  return files;
}

TEST(HlsRules, HoldInEverySynthesizableSource) {
  const auto files = synthesizable_sources();
  ASSERT_GE(files.size(), 27u) << "expected src/hw, the kernels' _hw.hpp files and their tops";
  for (const fs::path& f : files) {
    for (const HlsViolation& v : check_hls_rules(read_file(f)))
      ADD_FAILURE() << f.string() << ":" << v.line << ": " << v.rule;
  }
}

}  // namespace
}  // namespace hf::test
