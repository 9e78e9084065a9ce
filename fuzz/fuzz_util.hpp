#pragma once
// What every fuzz target shares: a private scratch folder, the fuzzed bytes written as one file
// of a fixture dataset, and the rule that a parser may only fail with InputError (anything
// else escapes, and libFuzzer reports it as a crash, as it does ASan/UBSan findings and leaks).
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "hlsfusion/types.hpp"
#include "io/png.hpp"

namespace hf::fuzz {

namespace fs = std::filesystem;

/// A folder of this process, emptied at start (one per target and process). In /dev/shm when
/// there is one: on ext4 rewriting a file flushes it to disk at close (auto_da_alloc), which
/// makes a disk-backed target a hundred times slower.
inline const fs::path& scratch(const char* target) {
  static const fs::path dir = [&] {
    std::error_code ec;
    const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
    fs::path d = base / ("hf_fuzz_" + std::string(target) + "_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

inline void write_file(const fs::path& p, const uint8_t* data, size_t size) {
  std::error_code ec;
  fs::remove(p, ec);  // a new file, not a truncated one (see scratch)
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

inline void write_text(const fs::path& p, const std::string& s) {
  write_file(p, reinterpret_cast<const uint8_t*>(s.data()), s.size());
}

/// A small valid 16-bit depth PNG (the fixture's frames).
inline void write_depth_png(const fs::path& p, int w = 16, int h = 12) {
  Image<uint16_t> img(w, h);
  for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = static_cast<uint16_t>(1000 + 37 * i);
  io::write_png_u16(p.string(), img);
}

/// Runs `f`; InputError is the expected answer to bad input.
template <class F>
void expect_input_errors_only(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

}  // namespace hf::fuzz
