#pragma once
// Files that appear complete or not at all: written under a temporary name in the same folder
// and renamed over the final name (rename(2) is atomic within a file system), so a run stopped
// while writing never leaves a half-written file under a name a user or a tool trusts.
#include <functional>
#include <string>

namespace hf::io {

/// The temporary name write_atomically uses for `path`: "<dir>/.<name>.partial".
std::string partial_name(const std::string& path);

/// Calls write(temporary path), then renames it to `path`. On an exception the temporary file
/// is removed and the exception passes on; a failed rename throws InputError naming `path`.
void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write);

}  // namespace hf::io
