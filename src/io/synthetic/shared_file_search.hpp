#pragma once
// Finding the shared data folder (../shared beside the repository) from wherever a binary runs.
#include <string>
#include <vector>

namespace hf::io::synth {

/// The folders that may be `shared/`, in order: $HF_SHARED_DIR itself, then <d>/shared for d =
/// the working directory and 5 levels of its parents (so <d>/../shared for d up to 4 levels up),
/// then the same for the executable's folder (/proc/self/exe).
std::vector<std::string> shared_dir_candidates();

/// The first `<dir>/<relative>` that is a regular file, for dir in `dirs`; throws InputError
/// naming `relative` and listing every place looked at when none is.
std::string find_in_dirs(const std::string& relative, const std::vector<std::string>& dirs);

}  // namespace hf::io::synth
