// The HLS coding rules (tests/support/hls_rules.hpp) hold in the architectures' synthesizable
// sources: the HLS-level stages and element, the hls / hybrid tops and the block-level IP cores
// (src/fpga/arch/arch_*_top.*, arch_stages.hpp, arch_element.hpp). Their host drivers
// (arch_common, arch_coexistence, arch_block, arch_hls, designs) are PS code and exempt.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/hls_rules.hpp"

namespace hf::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> arch_synthesizable_sources() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(HF_SOURCE_DIR) / "src/fpga/arch")) {
    const std::string name = e.path().filename().string();
    const bool top = name.find("_top.") != std::string::npos;
    if (e.is_regular_file() && (top || name == "arch_stages.hpp" || name == "arch_element.hpp"))
      files.push_back(e.path());
  }
  return files;
}

TEST(ArchHlsRules, HoldInEverySynthesizableArchitectureSource) {
  const auto files = arch_synthesizable_sources();
  EXPECT_EQ(files.size(), 8u) << "arch_stages.hpp, arch_element.hpp and the hls, hybrid, block tops (.hpp, .cpp)";
  for (const fs::path& f : files) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    for (const HlsViolation& v : check_hls_rules(s.str()))
      ADD_FAILURE() << f.string() << ":" << v.line << ": " << v.rule;
  }
}

}  // namespace
}  // namespace hf::test
