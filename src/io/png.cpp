// PNG reading and writing with libpng.
//
// libpng reports errors by longjmp. Jumping over C++ destructors is undefined behaviour, so every
// libpng call that can fail runs inside a small function (decode_header, decode_rows, encode) whose
// locals are all trivially destructible; buffers and the png structs are owned by the callers,
// which turn the recorded message into an InputError after the jump has landed.
#include "io/png.hpp"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <vector>

#include "io/file_closer.hpp"
#include "io/png_probe.hpp"

namespace hf::io {
namespace {

// Larger than any depth camera; stops a corrupt header from asking for gigabytes.
constexpr png_uint_32 kMaxSide = 16384;

/// State shared with the libpng callbacks; plain data only (see the note at the top).
struct Context {
  const unsigned char* data = nullptr;  // reading: the whole file
  size_t size = 0;
  size_t pos = 0;
  char error[256] = {0};
};

void on_error(png_structp png, png_const_charp msg) {
  auto* ctx = static_cast<Context*>(png_get_error_ptr(png));
  std::snprintf(ctx->error, sizeof ctx->error, "%s", msg ? msg : "libpng error");
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // ancillary-chunk noise; errors still throw

void read_from_memory(png_structp png, png_bytep out, png_size_t n) {
  auto* ctx = static_cast<Context*>(png_get_io_ptr(png));
  if (n > ctx->size - ctx->pos) png_error(png, "file is truncated");
  std::memcpy(out, ctx->data + ctx->pos, n);
  ctx->pos += n;
}

struct Header {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0, interlace = 0;
};

bool decode_header(png_structp png, png_infop info, Header* h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_user_limits(png, kMaxSide, kMaxSide);
  png_read_info(png, info);
  png_get_IHDR(png, info, &h->width, &h->height, &h->bit_depth, &h->color_type, &h->interlace, nullptr, nullptr);
  return true;
}

bool decode_rows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  png_read_image(png, rows);
  png_read_end(png, nullptr);  // checks the rest of the stream, so trailing corruption is caught
  return true;
}

struct ReadStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadStructs() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

struct WriteStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~WriteStructs() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

std::vector<unsigned char> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  }
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path + ": read error");
  return bytes;
}

bool encode(png_structp png, png_infop info, std::FILE* f, int w, int h, int bit_depth, int color_type,
            png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), bit_depth, color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

/// Writes `bytes` (rows of `row_bytes`, already in PNG byte order) as one PNG file.
void write_png(const std::string& path, int w, int h, int bit_depth, int color_type, std::vector<unsigned char>& bytes,
               size_t row_bytes) {
  if (w <= 0 || h <= 0 || bytes.size() != row_bytes * static_cast<size_t>(h)) {
    throw InputError(path + ": cannot write an image of " + std::to_string(w) + "x" + std::to_string(h) + " px with " +
                     std::to_string(bytes.size()) + " bytes of data");
  }
  std::vector<png_bytep> rows(static_cast<size_t>(h));
  for (int y = 0; y < h; ++y) rows[y] = bytes.data() + static_cast<size_t>(y) * row_bytes;

  FileCloser file;
  file.f = std::fopen(path.c_str(), "wb");
  if (!file.f) throw InputError(path + ": cannot open for writing (" + std::strerror(errno) + ")");

  Context ctx;
  WriteStructs s;
  s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, on_error, on_warning);
  if (s.png) s.info = png_create_info_struct(s.png);
  if (!s.png || !s.info) throw InputError(path + ": out of memory creating the PNG writer");
  if (!encode(s.png, s.info, file.f, w, h, bit_depth, color_type, rows.data())) {
    std::fclose(file.f);
    file.f = nullptr;
    std::remove(path.c_str());  // no half-written file left behind
    throw InputError(path + ": cannot write PNG (" + ctx.error + ")");
  }
  std::FILE* f = file.f;
  file.f = nullptr;
  if (std::fflush(f) != 0 || std::ferror(f) || std::fclose(f) != 0) {
    throw InputError(path + ": write error (" + std::strerror(errno) + ")");
  }
}

}  // namespace

const char* png_color_type_name(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY:
      return "grayscale";
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return "grayscale+alpha";
    case PNG_COLOR_TYPE_RGB:
      return "RGB";
    case PNG_COLOR_TYPE_RGB_ALPHA:
      return "RGBA";
    case PNG_COLOR_TYPE_PALETTE:
      return "palette";
    default:
      return "unknown colour type";
  }
}

std::optional<PngProbe> probe_png(const std::string& path) {
  // Signature (8), IHDR length (4), "IHDR" (4), width (4), height (4), bit depth (1), colour type (1).
  unsigned char b[26];
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(b), sizeof b)) return std::nullopt;
  if (png_sig_cmp(b, 0, 8) != 0 || std::memcmp(b + 12, "IHDR", 4) != 0) return std::nullopt;
  auto be32 = [](const unsigned char* p) {
    return static_cast<uint32_t>(p[0]) << 24 | static_cast<uint32_t>(p[1]) << 16 | static_cast<uint32_t>(p[2]) << 8 |
           p[3];
  };
  PngProbe p;
  p.width = static_cast<int>(be32(b + 16) & 0x7fffffffu);
  p.height = static_cast<int>(be32(b + 20) & 0x7fffffffu);
  p.bit_depth = b[24];
  p.color_type = b[25];
  return p;
}

Image<uint16_t> read_png_u16(const std::string& path) {
  std::vector<unsigned char> bytes = read_file(path);
  if (bytes.empty()) throw InputError(path + ": empty file, expected a 16-bit grayscale PNG");
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) {
    throw InputError(path + ": not a PNG file (bad signature)");
  }

  Context ctx;
  ctx.data = bytes.data();
  ctx.size = bytes.size();
  ReadStructs s;
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, on_error, on_warning);
  if (s.png) s.info = png_create_info_struct(s.png);
  if (!s.png || !s.info) throw InputError(path + ": out of memory creating the PNG reader");
  png_set_read_fn(s.png, &ctx, read_from_memory);

  Header h;
  if (!decode_header(s.png, s.info, &h)) throw InputError(path + ": corrupt PNG (" + ctx.error + ")");
  if (h.bit_depth != 16 || h.color_type != PNG_COLOR_TYPE_GRAY) {
    throw InputError(path + " is " + std::to_string(h.bit_depth) + "-bit " + png_color_type_name(h.color_type) +
                     ", depth must be 16-bit grayscale");
  }

  const size_t w = h.width, rows_n = h.height, row_bytes = 2 * w;
  std::vector<unsigned char> pixels(row_bytes * rows_n);
  std::vector<png_bytep> rows(rows_n);
  for (size_t y = 0; y < rows_n; ++y) rows[y] = pixels.data() + y * row_bytes;
  if (!decode_rows(s.png, s.info, rows.data())) throw InputError(path + ": corrupt PNG (" + ctx.error + ")");

  // PNG stores 16-bit samples big-endian.
  Image<uint16_t> img(static_cast<int>(w), static_cast<int>(rows_n));
  for (size_t i = 0; i < img.data.size(); ++i) {
    img.data[i] = static_cast<uint16_t>(pixels[2 * i] << 8 | pixels[2 * i + 1]);
  }
  return img;
}

void write_png_u16(const std::string& path, const Image<uint16_t>& img) {
  std::vector<unsigned char> bytes(2 * img.data.size());
  for (size_t i = 0; i < img.data.size(); ++i) {
    bytes[2 * i] = static_cast<unsigned char>(img.data[i] >> 8);
    bytes[2 * i + 1] = static_cast<unsigned char>(img.data[i] & 0xff);
  }
  write_png(path, img.width, img.height, 16, PNG_COLOR_TYPE_GRAY, bytes,
            2 * static_cast<size_t>(std::max(img.width, 0)));
}

void write_png_rgb8(const std::string& path, const Image<Rgb8>& img) {
  std::vector<unsigned char> bytes(3 * img.data.size());
  for (size_t i = 0; i < img.data.size(); ++i) {
    bytes[3 * i] = img.data[i].r;
    bytes[3 * i + 1] = img.data[i].g;
    bytes[3 * i + 2] = img.data[i].b;
  }
  write_png(path, img.width, img.height, 8, PNG_COLOR_TYPE_RGB, bytes, 3 * static_cast<size_t>(std::max(img.width, 0)));
}

}  // namespace hf::io
