#pragma once
// Private to src/io: a FILE* closed when it goes out of scope, for the readers and writers that
// use stdio directly.
#include <cstdio>

namespace hf::io {

/// Owns `f` (may be null): fclose at scope exit. A writer that must check fclose's result takes
/// the pointer back (sets `f` to null) and closes it itself.
struct FileCloser {
  std::FILE* f = nullptr;
  ~FileCloser() {
    if (f) std::fclose(f);
  }
};

}  // namespace hf::io
