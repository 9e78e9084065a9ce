// The volume's storage (hlsfusion/huge_page_allocator.hpp): large blocks start on a 2 MiB
// boundary, so that the kernel can back them with transparent huge pages; small ones are plain.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "hlsfusion/huge_page_allocator.hpp"
#include "hlsfusion/types.hpp"

namespace hf::test {
namespace {

uintptr_t address(const void* p) { return reinterpret_cast<uintptr_t>(p); }

TEST(VolumeStorage, LargeVolumesStartOnAHugePageBoundary) {
  Volume vol(128, 4.0f);  // 8 MiB of voxels
  EXPECT_EQ(address(vol.voxels.data()) % HugePageAllocator<Voxel>::kHugePage, 0u);
  EXPECT_EQ(vol.voxels.size(), size_t{128} * 128 * 128);
  EXPECT_EQ(vol.voxels.front().tsdf, Voxel{}.tsdf);  // value-initialised as before
  EXPECT_EQ(vol.voxels.back().weight, 0);
  vol.voxels.back().weight = 7;  // every byte is writable, the last one included
  Volume copy = vol;
  EXPECT_EQ(address(copy.voxels.data()) % HugePageAllocator<Voxel>::kHugePage, 0u);
  EXPECT_EQ(std::memcmp(copy.voxels.data(), vol.voxels.data(), vol.voxels.size() * sizeof(Voxel)), 0);
}

TEST(VolumeStorage, SmallBlocksAndOddSizesWork) {
  std::vector<int, HugePageAllocator<int>> small(10, 3);
  EXPECT_EQ(small[9], 3);
  // Just over one huge page: the block is rounded up to two, the tail unused.
  std::vector<uint8_t, HugePageAllocator<uint8_t>> odd(HugePageAllocator<uint8_t>::kHugePage + 1, 1);
  EXPECT_EQ(address(odd.data()) % HugePageAllocator<uint8_t>::kHugePage, 0u);
  EXPECT_EQ(odd.back(), 1);
  odd.resize(5);  // shrinking keeps the block; shrink_to_fit moves to a small one
  odd.shrink_to_fit();
  EXPECT_EQ(odd.size(), 5u);
  EXPECT_EQ(odd[4], 1);
}

TEST(VolumeStorage, ImpossibleSizesThrowInsteadOfOverflowing) {
  HugePageAllocator<Voxel> a;
  EXPECT_THROW(a.allocate(static_cast<size_t>(-1) / 2), std::bad_array_new_length);
}

}  // namespace
}  // namespace hf::test
