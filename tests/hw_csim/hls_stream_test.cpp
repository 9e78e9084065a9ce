// Our hls::stream (src/hw/csim/hls_stream.h): FIFO order, the Vitis API, a read while empty
// throwing an error that names the stream, leftover data recorded at destruction.
#include <hls_stream.h>
#include <gtest/gtest.h>

#include <string>
#include <type_traits>

namespace {

TEST(HlsStream, FifoOrderAndApi) {
  hls::stream<int> s("fifo");
  EXPECT_TRUE(s.empty());
  EXPECT_FALSE(s.full());  // no depth given: never full
  s.write(1);
  s << 2;
  EXPECT_TRUE(s.write_nb(3));
  EXPECT_EQ(s.size(), 3u);
  EXPECT_EQ(s.read(), 1);
  int v = 0;
  s >> v;
  EXPECT_EQ(v, 2);
  s.read(v);
  EXPECT_EQ(v, 3);
  EXPECT_TRUE(s.empty());
  v = 7;
  EXPECT_FALSE(s.read_nb(v));
  EXPECT_EQ(v, 7);
  s.write(9);
  EXPECT_TRUE(s.read_nb(v));
  EXPECT_EQ(v, 9);
  EXPECT_EQ(s.name(), "fifo");
  static_assert(!std::is_copy_constructible_v<hls::stream<int>>);
  static_assert(!std::is_copy_assignable_v<hls::stream<int>>);
}

TEST(HlsStream, DepthOnlyInformsFull) {
  hls::stream<int, 2> s;
  s.write(1);
  EXPECT_FALSE(s.full());
  s.write(2);
  EXPECT_TRUE(s.full());
  s.write(3);  // writes never block or fail in C-simulation
  EXPECT_EQ(s.size(), 3u);
  EXPECT_EQ(s.read() + s.read() + s.read(), 6);
}

TEST(HlsStream, ReadWhileEmptyThrowsNamingTheStream) {
  hls::stream<float> s("depth_in");
  s.write(1.0f);
  s.read();
  try {
    s.read();
    FAIL() << "no exception";
  } catch (const hls::csim::stream_error& e) {
    EXPECT_EQ(std::string(e.what()), "hls::stream 'depth_in': read while empty");
  }
  float f;
  EXPECT_THROW(s >> f, hls::csim::stream_error);
  EXPECT_THROW(s.read(f), std::runtime_error);
  // Unnamed streams get a generated name.
  hls::stream<int> u;
  EXPECT_EQ(u.name().rfind("stream#", 0), 0u);
  try {
    u.read();
  } catch (const hls::csim::stream_error& e) {
    EXPECT_EQ(std::string(e.what()), "hls::stream '" + u.name() + "': read while empty");
  }
  hls::stream<int> u2;
  EXPECT_NE(u.name(), u2.name());
}

TEST(HlsStream, LeftoverDataIsRecorded) {
  const unsigned long long before = hls::csim::leftover_count();
  { hls::stream<int> drained("drained"); drained.write(1); drained.read(); }
  EXPECT_EQ(hls::csim::leftover_count(), before);
  {
    hls::stream<int> s("vertex_out");
    s.write(1);
    s.write(2);
  }
  EXPECT_EQ(hls::csim::leftover_count(), before + 1);
  EXPECT_EQ(hls::csim::last_leftover(), "hls::stream 'vertex_out' destroyed with 2 element(s) left");
  { hls::stream<int> t("x"); t.write(0); }
  EXPECT_EQ(hls::csim::leftover_count(), before + 2);
  EXPECT_EQ(hls::csim::last_leftover(), "hls::stream 'x' destroyed with 1 element(s) left");
}

// The storage is a chain of recycled blocks (hls_stream.h): order and size must survive a FIFO
// that never drains crossing many blocks, a drained one starting over in the block it keeps, and
// elements that own memory (std::string: constructed and destroyed in place).
TEST(HlsStream, StaysInOrderAcrossBlocksAndDrains) {
  hls::stream<std::string> s("interleaved");
  long written = 0, read = 0;
  for (int step = 0; step < 20000; ++step) {  // three in, two out: never empty, grows slowly
    for (int k = 0; k < 3; ++k) s.write(std::to_string(written++));
    for (int k = 0; k < 2; ++k) ASSERT_EQ(s.read(), std::to_string(read++));
    ASSERT_EQ(s.size(), static_cast<size_t>(written - read));
  }
  std::string v;
  while (s.read_nb(v)) ASSERT_EQ(v, std::to_string(read++));
  EXPECT_EQ(read, written);
  EXPECT_TRUE(s.empty());
  for (int frame = 0; frame < 3; ++frame) {  // drained and refilled, as a stream reused per frame
    for (int k = 0; k < 5000; ++k) s << std::to_string(k);
    EXPECT_EQ(s.size(), 5000u);
    for (int k = 0; k < 5000; ++k) ASSERT_EQ(s.read(), std::to_string(k));
    EXPECT_TRUE(s.empty());
  }
}

}  // namespace
