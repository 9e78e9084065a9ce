#include "cli_common.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hlsfusion/types.hpp"

namespace hf::cli {

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

std::vector<float> parse_numbers(const std::string& text, size_t n, const std::string& flag) {
  std::vector<float> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    size_t used = 0;
    float v = 0;
    try {
      v = std::stof(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw UsageError(flag + ": '" + item + "' is not a number (expected " + std::to_string(n) +
                       " comma-separated numbers, got '" + text + "')");
    out.push_back(v);
  }
  if (out.size() != n)
    throw UsageError(flag + ": expected " + std::to_string(n) + " comma-separated numbers, got '" + text + "'");
  return out;
}

size_t frames_to_process(long long requested, bool given, size_t available) {
  if (given && requested <= 0) throw UsageError("--frames must be a positive number of frames (got " + std::to_string(requested) + ")");
  if (!given) return available;
  return std::min(static_cast<size_t>(requested), available);
}

void write_json(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write");
  out << j.dump(2) << "\n";
  if (!out) throw InputError(path + ": write failed");
}

void make_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) throw InputError(dir + ": cannot create output directory (" + ec.message() + ")");
}

Progress::Progress(size_t total, bool enabled)
    : total_(total), enabled_(enabled), tty_(isatty(fileno(stderr))), start_s_(now_s()) {}

void Progress::update(size_t done, const std::string& detail) {
  if (!enabled_) return;
  const double t = now_s();
  if (t - last_s_ < (tty_ ? 0.2 : 5.0) && done != total_) return;
  last_s_ = t;
  const double elapsed = t - start_s_;
  const double eta = done > 0 ? elapsed / done * (total_ - done) : 0;
  std::fprintf(stderr, "%s[%5zu/%zu] %5.1f%%  %s  elapsed %.0fs  eta %.0fs%s", tty_ ? "\r" : "", done, total_,
               total_ ? 100.0 * done / total_ : 100.0, detail.c_str(), elapsed, eta, tty_ ? "\033[K" : "\n");
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_ && tty_) std::fprintf(stderr, "\n");
}

ScheduleTable schedule_table(const std::string& schedule, const std::string& hw_kernels) {
  ScheduleTable t(parse_schedule(schedule));
  std::stringstream ss(hw_kernels);
  for (std::string name; std::getline(ss, name, ',');) {
    if (name.empty()) continue;
    const Kernel k = parse_kernel(name);
    if (!has_hw_design(k)) throw UsageError("--hw " + name + ": it runs on the CPU in every schedule (no hw design)");
    t[k] = Schedule::hw;
  }
  return t;
}

}  // namespace hf::cli
