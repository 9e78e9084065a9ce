#pragma once
// Our C-simulation hls::stream<T> (docs/csim.md): an unbounded FIFO with Vitis's API, plus the
// checks that make a sequential C-simulation catch dataflow bugs. A read from an empty stream
// throws hls::csim::stream_error naming the stream (Vitis prints a warning and returns garbage);
// a stream destroyed with data left is recorded (hls::csim::leftover_count / last_leftover, used
// by hf::hw::StreamHygiene) and reported on stderr, since a destructor must not throw.
#include <atomic>
#include <cstddef>
#include <cstdio>
#include <new>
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

namespace detail {
/// A block of a stream's elements. Blocks come from a per-thread pool of their element type and
/// go back to it, never to the heap: a C-simulated frame pushes and pops hundreds of thousands of
/// elements through locally created streams, and std::deque's malloc/free of a 512-byte block
/// every few elements (and the page faults of the memory the heap gave back in between) were a
/// tenth of a C-simulated SLAM frame.
template <class T>
struct fifo_block {
  static constexpr std::size_t capacity = sizeof(T) >= 256 ? 16 : 4096 / sizeof(T);
  fifo_block* next = nullptr;
  alignas(T) unsigned char storage[capacity * sizeof(T)];
  T* slot(std::size_t i) { return reinterpret_cast<T*>(storage) + i; }
};

template <class T>
class fifo_block_pool {
 public:
  /// A block from this thread's pool (a new one when it is empty).
  static fifo_block<T>* acquire() {
    fifo_block_pool* p = of_this_thread();
    if (p && p->free_) {
      fifo_block<T>* b = p->free_;
      p->free_ = b->next;
      b->next = nullptr;
      return b;
    }
    return new fifo_block<T>();
  }
  /// Back to this thread's pool (to the heap once the thread's pool is gone: a stream destroyed
  /// during the thread's exit).
  static void release(fifo_block<T>* b) {
    fifo_block_pool* p = of_this_thread();
    if (!p) {
      delete b;
      return;
    }
    b->next = p->free_;
    p->free_ = b;
  }

 private:
  ~fifo_block_pool() {
    while (free_) {
      fifo_block<T>* b = free_;
      free_ = b->next;
      delete b;
    }
    gone() = true;
  }
  static bool& gone() {  // trivially destructible, so readable after the pool's destructor ran
    static thread_local bool g = false;
    return g;
  }
  static fifo_block_pool* of_this_thread() {
    if (gone()) return nullptr;
    static thread_local fifo_block_pool pool;
    return &pool;
  }

  fifo_block<T>* free_ = nullptr;
};
}  // namespace detail

}  // namespace csim

/// FIFO channel between the processes of a DATAFLOW region. DEPTH (0: unspecified) only
/// informs full(): a sequential C-simulation runs each process to completion, so a producer
/// writes a whole frame before its consumer starts and writes can never be allowed to block.
/// The elements live in a chain of blocks (csim::detail::fifo_block) recycled per thread.
template <class T, int DEPTH = 0>
class stream {
  using block = csim::detail::fifo_block<T>;
  using pool = csim::detail::fifo_block_pool<T>;

 public:
  stream() : name_(csim::detail::next_name()) {}
  explicit stream(const char* name) : name_(name ? name : csim::detail::next_name()) {}
  explicit stream(const std::string& name) : name_(name) {}
  stream(const stream&) = delete;  // as in Vitis: a stream is a channel, not a value
  stream& operator=(const stream&) = delete;
  ~stream() {
    if (!empty()) csim::detail::record_leftover(name_, size_);
    while (size_ > 0) pop_front();
    if (head_) pool::release(head_);
  }

  bool empty() const { return size_ == 0; }
  /// True only when a depth was given and that many elements are queued.
  bool full() const { return DEPTH > 0 && size_ >= std::size_t(DEPTH); }
  std::size_t size() const { return size_; }
  const std::string& name() const { return name_; }

  void write(const T& v) {
    if (!tail_) {
      head_ = tail_ = pool::acquire();
      head_index_ = tail_index_ = 0;
    } else if (tail_index_ == block::capacity) {
      tail_->next = pool::acquire();
      tail_ = tail_->next;
      tail_index_ = 0;
    }
    new (tail_->slot(tail_index_)) T(v);
    ++tail_index_;
    ++size_;
  }
  /// Never fails in C-simulation (see the class comment).
  bool write_nb(const T& v) {
    write(v);
    return true;
  }
  stream& operator<<(const T& v) {
    write(v);
    return *this;
  }

  T read() {
    if (empty()) throw csim::stream_error("hls::stream '" + name_ + "': read while empty");
    return take_front();
  }
  void read(T& v) { v = read(); }
  /// False (and v unchanged) when empty.
  bool read_nb(T& v) {
    if (empty()) return false;
    v = take_front();
    return true;
  }
  stream& operator>>(T& v) {
    read(v);
    return *this;
  }

 private:
  // The oldest element, moved out and removed (the stream is not empty).
  T take_front() {
    T v = std::move(*head_->slot(head_index_));
    pop_front();
    return v;
  }
  // Destroys the oldest element; a block left behind goes back to the pool, and a stream that
  // drains starts again at the front of the block it keeps.
  void pop_front() {
    head_->slot(head_index_)->~T();
    ++head_index_;
    --size_;
    if (size_ == 0) {  // then head_ is tail_: keep it and start at its front again
      head_index_ = tail_index_ = 0;
    } else if (head_index_ == block::capacity) {
      block* done = head_;
      head_ = head_->next;
      head_index_ = 0;
      pool::release(done);
    }
  }

  block* head_ = nullptr;  // the oldest element is head_->slot(head_index_)
  block* tail_ = nullptr;  // the next write goes to tail_->slot(tail_index_)
  std::size_t head_index_ = 0, tail_index_ = 0, size_ = 0;
  std::string name_;
};

}  // namespace hls
