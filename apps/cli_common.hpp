#pragma once
// Helpers shared by the CLI's subcommands.
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "hlsfusion/kernels.hpp"

namespace hf::cli {

/// Usage error: exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Parses "a,b,c" into exactly n finite numbers; throws UsageError naming the flag.
std::vector<float> parse_numbers(const std::string& text, size_t n, const std::string& flag);

/// Frames to process: all when `requested` is 0 (not given), else min(requested, available);
/// throws UsageError for a negative or zero --frames.
size_t frames_to_process(long long requested, bool given, size_t available);

/// The schedule table of `--schedule S [--hw k1,k2]`: every kernel on S, then the listed kernels
/// on hw. Throws std::invalid_argument for unknown names, UsageError for a kernel without a hw design.
hf::ScheduleTable schedule_table(const std::string& schedule, const std::string& hw_kernels);

/// Writes `j` pretty-printed to `path`; throws InputError naming it.
void write_json(const std::string& path, const nlohmann::json& j);

/// Creates the directory (and parents); throws InputError naming it.
void make_directory(const std::string& dir);

/// Progress line on stderr: rewrites one line on a terminal, prints every ~5 s otherwise.
class Progress {
 public:
  Progress(size_t total, bool enabled);
  void update(size_t done, const std::string& detail);
  void finish();

 private:
  size_t total_;
  bool enabled_, tty_;
  double start_s_, last_s_ = -1e9;
};

}  // namespace hf::cli
