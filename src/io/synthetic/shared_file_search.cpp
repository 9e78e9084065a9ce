// Locating ../shared/data files from the working directory, the executable and HF_SHARED_DIR.
#include "io/synthetic/shared_file_search.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "hlsfusion/types.hpp"

namespace hf::io::synth {
namespace fs = std::filesystem;

namespace {

/// dir/shared for dir = start and up to `levels` of its parents.
void add_with_parents(fs::path start, int levels, std::vector<std::string>& out) {
  for (int i = 0; i <= levels && !start.empty(); ++i) {
    out.push_back((start / "shared").string());
    if (start == start.parent_path()) break;
    start = start.parent_path();
  }
}

}  // namespace

std::vector<std::string> shared_dir_candidates() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("HF_SHARED_DIR"); env && *env) dirs.emplace_back(env);
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (!ec) add_with_parents(cwd, 5, dirs);
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) add_with_parents(exe.parent_path(), 5, dirs);
  return dirs;
}

std::string find_in_dirs(const std::string& relative, const std::vector<std::string>& dirs) {
  std::string looked;
  for (const std::string& d : dirs) {
    const fs::path p = fs::path(d) / relative;
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.string();
    looked += "\n  " + p.string();
  }
  throw InputError("cannot find " + relative + " (set HF_SHARED_DIR to the folder holding data/, or pass the file); looked in:" +
                   (looked.empty() ? std::string(" nowhere") : looked));
}

}  // namespace hf::io::synth
