// open_dataset's layout detection and its refusals of paths that are no dataset.
#include <unistd.h>

#include "io/io_test_util.hpp"
#include "io/png.hpp"

namespace hf::io::test {
namespace {

TEST(OpenDataset, MissingPathIsNamed) {
  TempDir dir("open");
  const std::string p = dir.str("nothing");
  EXPECT_TRUE(fails_naming([&] { open_dataset(p); }, {p + ": no such file or directory"}));
  EXPECT_TRUE(fails_naming([&] { open_dataset(""); }, {"empty dataset path"}));
  write_text(dir.path() / "file", "x");
  const std::string through_file = dir.str("file/seq");
  EXPECT_TRUE(fails_naming([&] { open_dataset(through_file); }, {through_file}));
}

TEST(OpenDataset, UnknownLayoutSaysWhatWasExpected) {
  TempDir dir("open");
  write_text(dir.path() / "readme.md", "hello");
  fs::create_directories(dir.path() / "depth");
  EXPECT_TRUE(fails_naming([&] { open_dataset(dir.str()); },
                           {dir.str(), "unknown dataset layout", "depth.txt", "frame-NNNNNN.depth.png", ".raw"}));
  EXPECT_TRUE(fails_naming([&] { open_dataset(dir.str("readme.md")); }, {dir.str("readme.md"), "not a dataset"}));
}

TEST(OpenDataset, UnreadableFolderIsNamed) {
  TempDir dir("open");
  const fs::path locked = dir.path() / "locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::none);
  // Unprivileged: permission denied. As root the folder stays readable and is empty: unknown layout.
  EXPECT_TRUE(fails_naming([&] { open_dataset(locked.string()); }, {locked.string()}));
  if (::geteuid() != 0) {
    EXPECT_TRUE(fails_naming([&] { open_dataset(locked.string()); }, {locked.string(), "ermission denied"}));
  }
  fs::permissions(locked, fs::perms::owner_all);
}

TEST(OpenDataset, ListFileStandsForItsFolder) {
  TempDir dir("open");
  const fs::path seq = dir.path() / "seq";
  fs::create_directories(seq / "depth");
  write_png_u16((seq / "depth" / "a.png").string(), Image<uint16_t>(8, 6, 1000));
  write_png_u16((seq / "depth" / "b.png").string(), Image<uint16_t>(8, 6, 2000));
  write_text(seq / "depth.txt", "1 depth/a.png\n2 depth/b.png\n");
  write_text(seq / "associations.txt", "2 depth/b.png 2 rgb/b.png\n");
  EXPECT_EQ(open_dataset((seq / "depth.txt").string())->size(), 2u);
  auto a = open_dataset((seq / "associations.txt").string());
  ASSERT_EQ(a->size(), 1u);
  EXPECT_EQ(a->frame(0).depth(0, 0), 2000);
  EXPECT_EQ(open_dataset(seq.string())->size(), 2u);  // the folder prefers the full depth.txt
}

TEST(OpenDataset, OverridesApplyToTumFolders) {
  TempDir dir("open");
  const fs::path seq = dir.path() / "seq";
  fs::create_directories(seq / "depth");
  write_png_u16((seq / "depth" / "a.png").string(), Image<uint16_t>(8, 6, 1000));
  write_text(seq / "depth.txt", "1 depth/a.png\n");
  DatasetOverrides o;
  o.camera = Intrinsics{100, 101, 4, 3};
  o.units_per_metre = 1000.0f;
  auto ds = open_dataset(seq.string(), o);
  EXPECT_EQ(ds->info().camera.fy, 101.0f);
  EXPECT_EQ(ds->info().units_per_metre, 1000.0f);
  EXPECT_EQ(ds->frame(0).units_per_metre, 1000.0f);
}

}  // namespace
}  // namespace hf::io::test
