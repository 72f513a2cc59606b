// PGM decoding and the format dispatch; PNG decoding is in png_reader.cc.
#include "engine/map/image_reader.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <memory>
#include <string>

namespace amloc {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f != nullptr) std::fclose(f);
  }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// A character reader over a PGM file that counts lines, for error messages.
class PgmScanner {
 public:
  explicit PgmScanner(std::FILE* f) : f_(f) {}

  int Get() {
    const int c = std::getc(f_);
    if (c == '\n') ++line_;
    return c;
  }
  int line() const { return line_; }
  std::FILE* file() const { return f_; }

  // Returns the next character that is neither whitespace nor inside a '#'
  // comment, or EOF.
  int SkipSpaceAndComments() {
    int c;
    while ((c = Get()) != EOF) {
      if (c == '#') {
        while ((c = Get()) != EOF && c != '\n' && c != '\r') {
        }
        continue;
      }
      if (!std::isspace(c)) return c;
    }
    return EOF;
  }

  enum class NumberStatus { kOk, kEof, kNotANumber, kTooLarge };

  // Reads an unsigned decimal number no larger than `limit`. The character that
  // ends it (whitespace, '#' or EOF) is consumed; a '#' starts a comment that is
  // skipped. `*ended_by_space` reports whether that character was whitespace.
  NumberStatus ReadNumber(std::int64_t limit, std::int64_t* out, bool* ended_by_space) {
    int c = SkipSpaceAndComments();
    if (c == EOF) return NumberStatus::kEof;
    if (!std::isdigit(c)) return NumberStatus::kNotANumber;
    std::int64_t value = 0;
    bool too_large = false;
    while (c != EOF && std::isdigit(c)) {
      if (!too_large) {
        value = value * 10 + (c - '0');
        if (value > limit) too_large = true;
      }
      c = Get();
    }
    *ended_by_space = c != EOF && std::isspace(c);
    if (c == '#') {
      while ((c = Get()) != EOF && c != '\n' && c != '\r') {
      }
    } else if (c != EOF && !std::isspace(c)) {
      return NumberStatus::kNotANumber;
    }
    if (too_large) return NumberStatus::kTooLarge;
    *out = value;
    return NumberStatus::kOk;
  }

 private:
  std::FILE* f_;
  int line_ = 1;
};

// Returns the number of bytes left in `f` after its current position, or -1.
long RemainingBytes(std::FILE* f) {
  const long here = std::ftell(f);
  if (here < 0 || std::fseek(f, 0, SEEK_END) != 0) return -1;
  const long end = std::ftell(f);
  if (end < 0 || std::fseek(f, here, SEEK_SET) != 0) return -1;
  return end - here;
}

// Returns `v` (0..maxval) scaled to 0..255 with rounding.
std::uint8_t ScaleTo8Bit(std::int64_t v, std::int64_t maxval) {
  if (maxval == 255) return static_cast<std::uint8_t>(v);
  return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);
}

std::string PixelName(std::int64_t index, int width) {
  return "pixel (" + std::to_string(index % width) + ", " + std::to_string(index / width) + ")";
}

}  // namespace

Result<Image> ReadImage(const std::string& path) {
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) return MakeError(path, 0, "", "cannot open image file");
  unsigned char magic[8] = {0};
  const std::size_t n = std::fread(magic, 1, sizeof(magic), f.get());
  f.reset();
  if (n >= 2 && magic[0] == 'P' && (magic[1] == '5' || magic[1] == '2')) return ReadPgm(path);
  static const unsigned char kPngMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n == 8 && std::equal(magic, magic + 8, kPngMagic)) return ReadPng(path);
  if (n == 0) return MakeError(path, 0, "", "image file is empty");
  return MakeError(path, 0, "", "not a PGM (P5/P2) or PNG image (unrecognised magic bytes)");
}

Result<Image> ReadPgm(const std::string& path) {
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) return MakeError(path, 0, "", "cannot open image file");
  PgmScanner in(f.get());
  const int m0 = in.Get(), m1 = in.Get();
  if (m0 != 'P' || (m1 != '5' && m1 != '2')) {
    return MakeError(path, 1, "magic", "not a PGM file (expected P5 or P2)");
  }
  const bool binary = m1 == '5';
  const int after_magic = in.Get();
  if (after_magic == EOF || !std::isspace(after_magic)) {
    return MakeError(path, in.line(), "magic", "expected whitespace after the P5/P2 magic");
  }

  // Header: width, height, maxval.
  std::int64_t header[3] = {0, 0, 0};
  static const char* const kHeaderFields[3] = {"width", "height", "maxval"};
  static const std::int64_t kHeaderLimits[3] = {kMaxImagePixels, kMaxImagePixels, 65535};
  bool ended_by_space = false;
  for (int i = 0; i < 3; ++i) {
    switch (in.ReadNumber(kHeaderLimits[i], &header[i], &ended_by_space)) {
      case PgmScanner::NumberStatus::kOk:
        break;
      case PgmScanner::NumberStatus::kEof:
        return MakeError(path, in.line(), kHeaderFields[i], "truncated header");
      case PgmScanner::NumberStatus::kNotANumber:
        return MakeError(path, in.line(), kHeaderFields[i], "not a decimal number");
      case PgmScanner::NumberStatus::kTooLarge:
        return MakeError(path, in.line(), kHeaderFields[i],
                         "too large (at most " + std::to_string(kHeaderLimits[i]) + ")");
    }
  }
  const std::int64_t width = header[0], height = header[1], maxval = header[2];
  if (width <= 0 || height <= 0) {
    return MakeError(path, in.line(), "size",
                     "image must have at least one pixel, got " + std::to_string(width) + " x " +
                         std::to_string(height));
  }
  if (width * height > kMaxImagePixels) {
    return MakeError(path, in.line(), "size",
                     std::to_string(width) + " x " + std::to_string(height) +
                         " pixels exceeds the limit of " + std::to_string(kMaxImagePixels));
  }
  if (maxval <= 0) return MakeError(path, in.line(), "maxval", "must be between 1 and 65535");
  if (binary && !ended_by_space) {
    return MakeError(path, in.line(), "maxval", "expected one whitespace byte before the pixels");
  }

  const std::int64_t count = width * height;
  const int sample_bytes = maxval > 255 ? 2 : 1;
  const long remaining = RemainingBytes(f.get());
  // Refuse before allocating: binary needs count·bytes, ASCII at least 2 bytes a value.
  const std::int64_t needed = binary ? count * sample_bytes : 2 * count - 1;
  if (remaining >= 0 && remaining < needed) {
    return MakeError(path, 0, "pixel data",
                     "truncated: " + std::to_string(width) + " x " + std::to_string(height) +
                         " image needs " + (binary ? "" : "at least ") + std::to_string(needed) +
                         " bytes of pixel data, file has " + std::to_string(remaining));
  }

  Image image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.channels = 1;
  image.pixels.resize(static_cast<std::size_t>(count));
  if (binary) {
    std::vector<std::uint8_t> raw(static_cast<std::size_t>(count) * sample_bytes);
    const std::size_t got = std::fread(raw.data(), 1, raw.size(), f.get());
    if (got != raw.size()) {
      return MakeError(path, 0, "pixel data",
                       "truncated: expected " + std::to_string(raw.size()) + " bytes, read " +
                           std::to_string(got));
    }
    for (std::int64_t i = 0; i < count; ++i) {
      const std::int64_t v =
          sample_bytes == 1 ? raw[i] : (std::int64_t{raw[2 * i]} << 8) | raw[2 * i + 1];
      if (v > maxval) {
        return MakeError(path, 0, "pixel data",
                         PixelName(i, image.width) + " value " + std::to_string(v) +
                             " exceeds maxval " + std::to_string(maxval));
      }
      image.pixels[i] = ScaleTo8Bit(v, maxval);
    }
    return image;
  }
  for (std::int64_t i = 0; i < count; ++i) {
    std::int64_t v = 0;
    switch (in.ReadNumber(maxval, &v, &ended_by_space)) {
      case PgmScanner::NumberStatus::kOk:
        break;
      case PgmScanner::NumberStatus::kEof:
        return MakeError(
            path, in.line(), "pixel data",
            "truncated: expected " + std::to_string(count) + " values, found " + std::to_string(i));
      case PgmScanner::NumberStatus::kNotANumber:
        return MakeError(path, in.line(), "pixel data",
                         PixelName(i, image.width) + " is not a decimal number");
      case PgmScanner::NumberStatus::kTooLarge:
        return MakeError(path, in.line(), "pixel data",
                         PixelName(i, image.width) + " exceeds maxval " + std::to_string(maxval));
    }
    image.pixels[i] = ScaleTo8Bit(v, maxval);
  }
  return image;
}

}  // namespace amloc
