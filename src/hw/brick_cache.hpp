#pragma once
// A non-blocking, set-associative LRU cache of bricks of a cubic grid (raycast's voxel scratchpad;
// any kernel that samples a 3-D grid along paths can use it). A brick is 2^SHIFT cells a side,
// stored with a one-value apron ((2^SHIFT + 1)^3 values) so that every cell's 2x2x2 corners lie in
// one brick, and split into 8 parity banks (x&1, y&1, z&1) so that those corners sit in 8
// different memories and are read in one cycle. SETS x WAYS entries; the caller picks the set (its
// own hash of the brick coordinates) and a key (the brick's index).
//
// The cache never stalls its user: a miss is answered "not there" and, when the refill engine is
// free, starts a refill of the set's least recently used way; the engine runs beside the user,
// one refill_step() per cycle: LATENCY steps of DRAM latency, then one value per step (x fastest,
// (2^SHIFT + 1)^3 steps), after which the entry is valid and most recently used. The entry is
// invalid from the start of its refill, so no lookup sees a half-written brick.
//
// Plain C++ with HLS pragmas (no ap_ types): unit-tested on its own (tests/hw/brick_cache_test.cpp).

namespace hf {
namespace hw {

template <class T, int SHIFT, int SETS, int WAYS, int LATENCY>
class BrickCache {
  static_assert(SHIFT >= 1 && SETS >= 1 && WAYS >= 1 && LATENCY >= 1, "BrickCache: bad geometry");

 public:
  enum : int {
    kCells = 1 << SHIFT,                               ///< cells per brick side
    kSide = kCells + 1,                                ///< stored values per side (apron)
    kBankSide = (kSide + 1) / 2,                       ///< values per side of one parity bank
    kBankWords = kBankSide * kBankSide * kBankSide,    ///< values per bank and entry
    kEntries = SETS * WAYS,
  };
  enum RefillState { kIdle = 0, kLatency = 1, kValues = 2 };

  BrickCache() {
    // clang-format off
#pragma HLS ARRAY_PARTITION variable=bank complete dim=1
#pragma HLS ARRAY_PARTITION variable=tag complete
#pragma HLS ARRAY_PARTITION variable=age complete
    // clang-format on
    reset();
  }

  /// Every entry invalid, the ways of each set aged 0 .. WAYS - 1, the engine idle.
  void reset() {
  bc_init:
    for (int e = 0; e < kEntries; ++e) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=kEntries max=kEntries
#pragma HLS UNROLL
      // clang-format on
      tag[e] = -1;
      age[e] = e % WAYS;
    }
    state = kIdle;
    count = 0;
    entry = key = x0 = y0 = z0 = ri = rj = rk = 0;
    refill_count = 0;
  }

  /// The way of `set` holding brick `k` (-1: a miss); `victim` becomes the set's LRU way.
  int lookup(int set, int k, int& victim) const {
    int way = -1;
    victim = 0;
  bc_ways:
    for (int w = 0; w < WAYS; ++w) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=WAYS max=WAYS
#pragma HLS UNROLL
      // clang-format on
      if (tag[set * WAYS + w] == k) way = w;
      if (age[set * WAYS + w] == WAYS - 1) victim = w;
    }
    return way;
  }

  /// LRU ages of a set: the way used becomes 0 (most recent), the younger ones age by one.
  void touch(int set, int way) {
    const int used = age[set * WAYS + way];
  bc_touch:
    for (int w = 0; w < WAYS; ++w) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=WAYS max=WAYS
#pragma HLS UNROLL
      // clang-format on
      int& g = age[set * WAYS + w];
      if (w == way) {
        g = 0;
      } else if (g < used) {
        ++g;
      }
    }
  }

  bool refill_idle() const { return state == kIdle; }

  /// Starts refilling way `way` of `set` (normally lookup()'s victim, touched as used) with brick
  /// `k`, whose lowest cell is (bx, by, bz) * 2^SHIFT. The engine must be idle.
  void start_refill(int set, int way, int k, int bx, int by, int bz) {
    touch(set, way);
    ++refill_count;
    state = kLatency;
    count = LATENCY;
    entry = set * WAYS + way;
    tag[entry] = -1;
    key = k;
    x0 = bx << SHIFT;
    y0 = by << SHIFT;
    z0 = bz << SHIFT;
  }

  /// One cycle of the refill engine: while busy, counts down the latency, then copies one value
  /// of the brick from the grid (n^3 values, x fastest; coordinates beyond n - 1 clamp, so edge
  /// bricks repeat the last plane) through src(x, y, z).
  template <class Source>
  void refill_step(const Source& src, int n) {
    if (state == kLatency) {
      if (--count == 0) state = kValues;
    } else if (state == kValues) {
      const int x = x0 + ri < n - 1 ? x0 + ri : n - 1;
      const int y = y0 + rj < n - 1 ? y0 + rj : n - 1;
      const int z = z0 + rk < n - 1 ? z0 + rk : n - 1;
      const int b = (ri & 1) | (rj & 1) << 1 | (rk & 1) << 2;
      bank[b][entry * kBankWords + (ri >> 1) + kBankSide * ((rj >> 1) + kBankSide * (rk >> 1))] = src(x, y, z);
      if (++ri == kSide) {
        ri = 0;
        if (++rj == kSide) {
          rj = 0;
          if (++rk == kSide) {
            // Complete: valid, and most recently used, so that the next refill cannot evict it
            // before the user that missed asks again.
            rk = 0;
            state = kIdle;
            tag[entry] = key;
            touch(entry / WAYS, entry % WAYS);
          }
        }
      }
    }
  }

  /// The 8 corners c[dz][dy][dx] of brick-local cell l (0 .. 2^SHIFT - 1 per axis) of entry e
  /// (set * WAYS + way), one from each parity bank, converted to U (the interpolation's type).
  template <class U>
  void corners(int e, const int (&l)[3], U (&c)[2][2][2]) const {
  bc_banks:
    for (int b = 0; b < 8; ++b) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=8 max=8
#pragma HLS UNROLL
      // clang-format on
      // Bank b holds the values whose parities are (b & 1, b >> 1 & 1, b >> 2 & 1); the corner of
      // the cell with those parities is at offset d = parity ^ (l & 1) on each axis.
      const int px = b & 1, py = (b >> 1) & 1, pz = (b >> 2) & 1;
      const int dx = px ^ (l[0] & 1), dy = py ^ (l[1] & 1), dz = pz ^ (l[2] & 1);
      const int addr = e * kBankWords + ((l[0] + dx) >> 1) + kBankSide * (((l[1] + dy) >> 1) + kBankSide * ((l[2] + dz) >> 1));
      c[dz][dy][dx] = bank[b][addr];
    }
  }

  /// Refills started since reset().
  unsigned refills() const { return refill_count; }

  // The storage, public as LineBuffer's is (tests and pragmas name it).
  T bank[8][kEntries * kBankWords];
  int tag[kEntries];  ///< key held by each entry, -1: invalid (empty or being refilled)
  int age[kEntries];  ///< LRU age within its set, 0 = most recent

 private:
  int state, count;        ///< refill engine: RefillState, latency steps left
  int entry, key;          ///< entry being refilled and the brick it will hold
  int x0, y0, z0;          ///< the brick's lowest grid coordinates
  int ri, rj, rk;          ///< next value within the brick
  unsigned refill_count;
};

}  // namespace hw
}  // namespace hf
