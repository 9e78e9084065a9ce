// The brick cache (src/hw/brick_cache.hpp) on its own: misses until a refill completes (after
// exactly the latency plus one step per stored value), hits then with every cell's corners equal
// to the grid's (edge bricks clamped), refills counted, the least recently used way evicted.
#include <gtest/gtest.h>

#include "hw/brick_cache.hpp"

namespace hf::test {
namespace {

// 4-cell bricks (5^3 stored values), 2 sets x 2 ways, 3 cycles of latency.
using Cache = hw::BrickCache<int, 2, 2, 2, 3>;
constexpr int kN = 10;  // grid side: bricks 0..2 per axis, the last one clamped at 9

struct Grid {
  int operator()(int x, int y, int z) const {
    EXPECT_TRUE(x >= 0 && x < kN && y >= 0 && y < kN && z >= 0 && z < kN) << x << " " << y << " " << z;
    return x + 100 * y + 10000 * z;
  }
};

int clamp_n(int v) { return v < kN - 1 ? v : kN - 1; }

/// Runs the engine until idle; returns the steps it took.
int finish(Cache& c) {
  int steps = 0;
  while (!c.refill_idle() && steps < 100000) {
    c.refill_step(Grid{}, kN);
    ++steps;
  }
  return steps;
}

/// Refills brick (bx, by, bz) (key k) into the victim way of `set`; returns that way.
int fill(Cache& c, int set, int k, int bx, int by, int bz) {
  int victim = -1;
  EXPECT_EQ(c.lookup(set, k, victim), -1) << "key " << k << " should miss before its refill";
  c.start_refill(set, victim, k, bx, by, bz);
  finish(c);
  return victim;
}

TEST(BrickCache, MissesUntilTheRefillCompletesThenHits) {
  Cache c;
  int victim = -1;
  EXPECT_EQ(c.lookup(0, 7, victim), -1);
  EXPECT_EQ(victim, 1) << "a fresh set's oldest way is its last";
  ASSERT_TRUE(c.refill_idle());
  c.start_refill(0, victim, 7, 1, 0, 2);
  EXPECT_EQ(c.refills(), 1u);
  EXPECT_FALSE(c.refill_idle());
  const int total = 3 + Cache::kSide * Cache::kSide * Cache::kSide;  // latency + 125 values
  for (int s = 0; s < total - 1; ++s) {
    c.refill_step(Grid{}, kN);
    int v = -1;
    ASSERT_EQ(c.lookup(0, 7, v), -1) << "hit after " << s + 1 << " of " << total << " steps";
  }
  c.refill_step(Grid{}, kN);
  EXPECT_TRUE(c.refill_idle());
  EXPECT_EQ(c.lookup(0, 7, victim), 1);
  EXPECT_EQ(victim, 0) << "the refilled way is the most recent: the other one is next out";
  EXPECT_EQ(c.lookup(1, 7, victim), -1) << "another set does not hold it";
}

TEST(BrickCache, CornersAreTheGridsValuesAndEdgeBricksClamp) {
  for (int bz : {0, 2}) {  // an inner brick and the clamped edge brick (cells 8..11 of a 10-grid)
    Cache c;
    const int way = fill(c, 1, 42, bz, 1, bz);
    const int e = 1 * 2 + way;
    for (int lz = 0; lz < Cache::kCells; ++lz)
      for (int ly = 0; ly < Cache::kCells; ++ly)
        for (int lx = 0; lx < Cache::kCells; ++lx) {
          const int l[3] = {lx, ly, lz};
          long c8[2][2][2];
          c.corners(e, l, c8);
          for (int dz = 0; dz < 2; ++dz)
            for (int dy = 0; dy < 2; ++dy)
              for (int dx = 0; dx < 2; ++dx) {
                const int x = clamp_n(4 * bz + lx + dx), y = clamp_n(4 + ly + dy), z = clamp_n(4 * bz + lz + dz);
                ASSERT_EQ(c8[dz][dy][dx], Grid{}(x, y, z)) << "brick " << bz << " cell " << lx << "," << ly << "," << lz;
              }
        }
  }
}

TEST(BrickCache, EvictsTheLeastRecentlyUsedWayAndCountsRefills) {
  Cache c;
  const int wa = fill(c, 0, 10, 0, 0, 0);
  const int wb = fill(c, 0, 11, 1, 0, 0);
  EXPECT_NE(wa, wb);
  int victim = -1;
  // Using key 10 makes key 11 the least recent: the next miss in set 0 replaces it.
  ASSERT_EQ(c.lookup(0, 10, victim), wa);
  c.touch(0, wa);
  EXPECT_EQ(c.lookup(0, 12, victim), -1);
  EXPECT_EQ(victim, wb);
  c.start_refill(0, victim, 12, 2, 0, 0);
  int v = -1;
  EXPECT_EQ(c.lookup(0, 11, v), -1) << "the victim is invalid from the start of its refill";
  EXPECT_EQ(c.lookup(0, 10, v), wa) << "the other way still hits during the refill";
  finish(c);
  EXPECT_EQ(c.lookup(0, 12, v), wb);
  EXPECT_EQ(c.lookup(0, 10, v), wa);
  EXPECT_EQ(c.refills(), 3u);
  // Set 1 is untouched by all of it.
  EXPECT_EQ(c.lookup(1, 10, v), -1);
  c.reset();
  EXPECT_EQ(c.refills(), 0u);
  EXPECT_EQ(c.lookup(0, 10, v), -1);
}

}  // namespace
}  // namespace hf::test
