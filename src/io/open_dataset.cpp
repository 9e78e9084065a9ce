// Recognises a dataset by its layout and hands it to the matching reader.
#include <algorithm>
#include <filesystem>

#include "io/dataset_readers.hpp"

namespace hf::io {
namespace fs = std::filesystem;
namespace {

const char* const kExpected =
    "expected a TUM RGB-D / ICL-NUIM folder (depth.txt or associations.txt), a 7-Scenes-style folder "
    "(frame-NNNNNN.depth.png) or a SLAMBench .raw file";

bool is_seven_scenes_name(const std::string& name) {
  return name.size() > 16 && name.compare(0, 6, "frame-") == 0 && name.compare(name.size() - 10, 10, ".depth.png") == 0;
}

std::unique_ptr<Dataset> open_folder(const std::string& path, const DatasetOverrides& overrides) {
  std::error_code ec;
  fs::directory_iterator it(path, ec);
  if (ec) throw InputError(path + ": cannot read directory (" + ec.message() + ")");
  bool tum = false, seven = false;
  std::vector<std::string> seqs;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) throw InputError(path + ": cannot read directory (" + ec.message() + ")");
    const std::string name = it->path().filename().string();
    if (name == "depth.txt" || name == "associations.txt") tum = tum || fs::is_regular_file(it->path());
    if (is_seven_scenes_name(name)) seven = true;
    if (name.compare(0, 4, "seq-") == 0 && fs::is_directory(it->path())) seqs.push_back(name);
  }
  if (tum) return open_tum_folder(path, overrides);
  if (seven) return open_seven_scenes_folder(path, overrides);
  if (!seqs.empty()) {
    std::sort(seqs.begin(), seqs.end());
    std::string list;
    for (const std::string& s : seqs) list += (list.empty() ? "" : ", ") + s;
    throw InputError(path + ": holds 7-Scenes sequences (" + list + "), not frames; pass one of them, e.g. " +
                     (fs::path(path) / seqs.front()).string());
  }
  throw InputError(path + ": unknown dataset layout; " + kExpected);
}

}  // namespace

std::unique_ptr<Dataset> open_dataset(const std::string& path, const DatasetOverrides& overrides) {
  if (path.empty()) throw InputError(std::string("empty dataset path; ") + kExpected);
  try {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) {
      if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory) {
        throw InputError(path + ": " + ec.message());
      }
      throw InputError(path + ": no such file or directory");
    }
    if (fs::is_directory(st)) return open_folder(path, overrides);
    const fs::path p(path);
    if (fs::is_regular_file(st)) {
      if (lower_case(p.extension().string()) == ".raw") return open_slambench_raw(path, overrides);
      // The list file of a TUM folder stands for its folder.
      const std::string name = p.filename().string();
      if (name == "depth.txt" || name == "associations.txt") {
        return open_tum_folder(fs::absolute(p).parent_path().string(), overrides, name);
      }
    }
    throw InputError(path + ": not a dataset; " + kExpected);
  } catch (const fs::filesystem_error& e) {
    const std::string file = e.path1().empty() ? path : e.path1().string();
    throw InputError(file + ": " + e.code().message());
  }
}

}  // namespace hf::io
