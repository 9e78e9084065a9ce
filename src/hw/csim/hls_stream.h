#pragma once
// Our C-simulation hls::stream<T> (docs/csim.md): an unbounded FIFO with Vitis's API, plus the
// checks that make a sequential C-simulation catch dataflow bugs. A read from an empty stream
// throws hls::csim::stream_error naming the stream (Vitis prints a warning and returns garbage);
// a stream destroyed with data left is recorded (hls::csim::leftover_count / last_leftover, used
// by hf::hw::StreamHygiene) and reported on stderr, since a destructor must not throw.
#include <atomic>
#include <cstddef>
#include <cstdio>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

namespace hls {
namespace csim {

/// A stream misuse found during C-simulation (read while empty).
class stream_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
struct leftover_log {
  std::atomic<unsigned long long> count{0};
  std::mutex mutex;
  std::string last;
};
inline leftover_log& log() {
  static leftover_log l;
  return l;
}
inline std::string next_name() {
  static std::atomic<unsigned long long> n{0};
  return "stream#" + std::to_string(++n);
}
inline void record_leftover(const std::string& name, std::size_t n) {
  const std::string msg =
      "hls::stream '" + name + "' destroyed with " + std::to_string(n) + " element(s) left";
  leftover_log& l = log();
  {
    std::lock_guard<std::mutex> lock(l.mutex);
    l.last = msg;
  }
  l.count.fetch_add(1);
  std::fprintf(stderr, "%s\n", msg.c_str());
}
}  // namespace detail

/// Number of streams destroyed with data left, process-wide.
inline unsigned long long leftover_count() { return detail::log().count.load(); }
/// "hls::stream 'NAME' destroyed with N element(s) left" for the latest such stream ("" if none).
inline std::string last_leftover() {
  detail::leftover_log& l = detail::log();
  std::lock_guard<std::mutex> lock(l.mutex);
  return l.last;
}

}  // namespace csim

/// FIFO channel between the processes of a DATAFLOW region. DEPTH (0: unspecified) only
/// informs full(): a sequential C-simulation runs each process to completion, so a producer
/// writes a whole frame before its consumer starts and writes can never be allowed to block.
template <class T, int DEPTH = 0>
class stream {
 public:
  stream() : name_(csim::detail::next_name()) {}
  explicit stream(const char* name) : name_(name ? name : csim::detail::next_name()) {}
  explicit stream(const std::string& name) : name_(name) {}
  stream(const stream&) = delete;  // as in Vitis: a stream is a channel, not a value
  stream& operator=(const stream&) = delete;
  ~stream() {
    if (!q_.empty()) csim::detail::record_leftover(name_, q_.size());
  }

  bool empty() const { return q_.empty(); }
  /// True only when a depth was given and that many elements are queued.
  bool full() const { return DEPTH > 0 && q_.size() >= std::size_t(DEPTH); }
  std::size_t size() const { return q_.size(); }
  const std::string& name() const { return name_; }

  void write(const T& v) { q_.push_back(v); }
  /// Never fails in C-simulation (see the class comment).
  bool write_nb(const T& v) {
    q_.push_back(v);
    return true;
  }
  stream& operator<<(const T& v) {
    write(v);
    return *this;
  }

  T read() {
    if (q_.empty()) throw csim::stream_error("hls::stream '" + name_ + "': read while empty");
    T v = std::move(q_.front());
    q_.pop_front();
    return v;
  }
  void read(T& v) { v = read(); }
  /// False (and v unchanged) when empty.
  bool read_nb(T& v) {
    if (q_.empty()) return false;
    v = std::move(q_.front());
    q_.pop_front();
    return true;
  }
  stream& operator>>(T& v) {
    read(v);
    return *this;
  }

 private:
  std::deque<T> q_;
  std::string name_;
};

}  // namespace hls
