// PNG decoding with libpng. Every colour type and bit depth is normalised to 8-bit
// gray, gray+alpha, RGB or RGBA (palette expanded, tRNS turned into alpha, 16-bit
// samples scaled); no gamma correction is applied, as in ROS map_server.
//
// libpng reports errors by longjmp. The function that calls setjmp (DecodePng)
// holds no objects with destructors, and its output lives in the caller's frame,
// so a longjmp skips no destructor and leaves no half-changed local behind.
#include <png.h>

#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "engine/map/image_reader.h"

namespace amloc {
namespace {

struct PngDecodeState {
  char message[256] = {0};
  Image* image = nullptr;
  std::vector<png_bytep>* rows = nullptr;
};

void OnPngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngDecodeState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof(state->message), "%s", message);
  png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}  // The engine does not print.

// Resizes the caller's buffers. Kept out of DecodePng so that no C++ temporaries
// live in the frame that setjmp returns to.
bool AllocateImage(PngDecodeState* state, int width, int height, int channels) {
  try {
    state->image->width = width;
    state->image->height = height;
    state->image->channels = channels;
    state->image->pixels.assign(static_cast<std::size_t>(width) * height * channels, 0);
    state->rows->resize(static_cast<std::size_t>(height));
    for (int r = 0; r < height; ++r) {
      (*state->rows)[r] =
          state->image->pixels.data() + static_cast<std::size_t>(r) * width * channels;
    }
    return true;
  } catch (const std::bad_alloc&) {
    return false;
  }
}

// Decodes `f` into `state->image`; returns false with `state->message` set on error.
bool DecodePng(std::FILE* f, PngDecodeState* state) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, state, OnPngError, OnPngWarning);
  if (png == nullptr) {
    std::snprintf(state->message, sizeof(state->message), "cannot create the PNG decoder");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::snprintf(state->message, sizeof(state->message), "cannot create the PNG decoder");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, f);
  // Dimensions are checked below against kMaxImagePixels; lift libpng's own caps.
  png_set_user_limits(png, 0x7fffffff, 0x7fffffff);
  png_read_info(png, info);

  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  if (static_cast<std::int64_t>(width) * height > kMaxImagePixels) {
    std::snprintf(state->message, sizeof(state->message),
                  "%u x %u pixels exceeds the limit of %lld", width, height,
                  static_cast<long long>(kMaxImagePixels));
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const int color_type = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (bit_depth == 16) png_set_scale_16(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);

  const int channels = png_get_channels(png, info);
  if (png_get_bit_depth(png, info) != 8 || channels < 1 || channels > 4) {
    std::snprintf(state->message, sizeof(state->message), "unsupported PNG layout");
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (!AllocateImage(state, static_cast<int>(width), static_cast<int>(height), channels)) {
    std::snprintf(state->message, sizeof(state->message), "out of memory for %u x %u pixels", width,
                  height);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_read_image(png, state->rows->data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f != nullptr) std::fclose(f);
  }
};

}  // namespace

Result<Image> ReadPng(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) return MakeError(path, 0, "", "cannot open image file");
  // Refuse absurd dimensions from the IHDR (always the first chunk) before libpng
  // reads on: a file that claims a huge image need not reach its pixel data.
  unsigned char head[26] = {0};
  if (std::fread(head, 1, sizeof(head), f.get()) == sizeof(head) &&
      std::memcmp(head + 12, "IHDR", 4) == 0) {
    auto be32 = [&](int at) {
      return (std::uint32_t{head[at]} << 24) | (std::uint32_t{head[at + 1]} << 16) |
             (std::uint32_t{head[at + 2]} << 8) | head[at + 3];
    };
    const std::uint32_t width = be32(16), height = be32(20);
    // In 64 unsigned bits: two 32-bit sizes cannot overflow it (they can a signed one).
    if (std::uint64_t{width} * height > static_cast<std::uint64_t>(kMaxImagePixels)) {
      return MakeError(path, 0, "size",
                       "bad PNG: " + std::to_string(width) + " x " + std::to_string(height) +
                           " pixels exceeds the limit of " + std::to_string(kMaxImagePixels));
    }
    // Nor may a small file claim a large image: deflate packs at most 1032 bytes
    // into one, so the filtered rows (one filter byte each, samples packed) need
    // at least 1/1032 of their size in the file. Refused before the pixels are
    // allocated.
    const int bit_depth = head[24];
    const int samples = head[25] == 2 ? 3 : head[25] == 4 ? 2 : head[25] == 6 ? 4 : 1;
    const std::int64_t row_bytes = (std::int64_t{width} * samples * bit_depth + 7) / 8 + 1;
    const std::int64_t raw_bytes = row_bytes * height;
    const long file_bytes = std::fseek(f.get(), 0, SEEK_END) == 0 ? std::ftell(f.get()) : -1;
    constexpr std::int64_t kMaxDeflateRatio = 1032;
    if (file_bytes >= 0 && raw_bytes > kMaxDeflateRatio * file_bytes + 4096) {
      return MakeError(path, 0, "size",
                       "bad PNG: " + std::to_string(width) + " x " + std::to_string(height) +
                           " pixels need at least " + std::to_string(raw_bytes / kMaxDeflateRatio) +
                           " bytes of compressed data, the file has " + std::to_string(file_bytes) +
                           " (truncated?)");
    }
  }
  std::rewind(f.get());
  Image image;
  std::vector<png_bytep> rows;
  PngDecodeState state;
  state.image = &image;
  state.rows = &rows;
  if (!DecodePng(f.get(), &state)) {
    return MakeError(path, 0, "", std::string("bad PNG: ") + state.message);
  }
  return image;
}

}  // namespace amloc
