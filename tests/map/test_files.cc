#include "tests/map/test_files.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <utility>

namespace amloc::test {

std::string MapFixture(const std::string& name) {
  return std::string(AMLOC_TEST_DATA_DIR) + "/maps/" + name;
}

namespace {

int ChannelsOf(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY:
    case PNG_COLOR_TYPE_PALETTE:
      return 1;
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return 2;
    case PNG_COLOR_TYPE_RGB:
      return 3;
    default:
      return 4;
  }
}

// Encodes packed rows; no C++ objects with destructors live in this frame.
bool Encode(std::FILE* f, const PngSpec& spec, std::vector<png_bytep>* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, spec.width, spec.height, spec.bit_depth, spec.color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (spec.color_type == PNG_COLOR_TYPE_PALETTE) {
    png_set_PLTE(png, info, reinterpret_cast<png_const_colorp>(spec.palette_rgb.data()),
                 static_cast<int>(spec.palette_rgb.size() / 3));
    if (!spec.trns.empty()) {
      png_set_tRNS(png, info, spec.trns.data(), static_cast<int>(spec.trns.size()), nullptr);
    }
  }
  png_write_info(png, info);
  png_write_image(png, rows->data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

bool WritePng(const std::string& path, const PngSpec& spec) {
  const int channels = ChannelsOf(spec.color_type);
  const int samples_per_row = spec.width * channels;
  // Pack samples MSB first into bytes.
  const std::size_t row_bytes =
      (static_cast<std::size_t>(samples_per_row) * spec.bit_depth + 7) / 8;
  std::vector<std::vector<std::uint8_t>> packed(spec.height, std::vector<std::uint8_t>(row_bytes));
  for (int r = 0; r < spec.height; ++r) {
    for (int i = 0; i < samples_per_row; ++i) {
      const int v = spec.samples[static_cast<std::size_t>(r) * samples_per_row + i];
      if (spec.bit_depth == 16) {
        packed[r][2 * i] = static_cast<std::uint8_t>(v >> 8);
        packed[r][2 * i + 1] = static_cast<std::uint8_t>(v & 0xff);
      } else if (spec.bit_depth == 8) {
        packed[r][i] = static_cast<std::uint8_t>(v);
      } else {
        const int per_byte = 8 / spec.bit_depth;
        const int shift = 8 - spec.bit_depth * (1 + i % per_byte);
        packed[r][i / per_byte] |= static_cast<std::uint8_t>(v << shift);
      }
    }
  }
  std::vector<png_bytep> rows(spec.height);
  for (int r = 0; r < spec.height; ++r) rows[r] = packed[r].data();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool ok = Encode(f, spec, &rows);
  std::fclose(f);
  return ok;
}

PngSpec MakePng(int width, int height, int color_type, std::vector<int> samples) {
  PngSpec spec;
  spec.width = width;
  spec.height = height;
  spec.color_type = color_type;
  spec.samples = std::move(samples);
  return spec;
}

PngSpec PatternPng(int width, int height, int color_type, int step) {
  std::vector<int> samples(static_cast<std::size_t>(width) * height * ChannelsOf(color_type));
  for (std::size_t i = 0; i < samples.size(); ++i) samples[i] = (i * step) % 256;
  return MakePng(width, height, color_type, std::move(samples));
}

std::string BigEndian16(const std::vector<int>& values) {
  std::string bytes;
  for (int v : values) {
    bytes.push_back(static_cast<char>(v >> 8));
    bytes.push_back(static_cast<char>(v & 0xff));
  }
  return bytes;
}

std::string RosYaml(const std::string& image, const std::string& extra) {
  return "image: " + image +
         "\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" +
         extra;
}

}  // namespace amloc::test
