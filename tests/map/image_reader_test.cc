// PGM and PNG decoding, and every malformed image the reader must refuse.
#include "engine/map/image_reader.h"

#include <png.h>
#include <zlib.h>

#include <catch2/catch.hpp>
#include <string>

#include "tests/map/test_files.h"
#include "tests/support/files.h"
#include "tests/support/refusals.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::BigEndian16;
using test::CheckMissingRefused;
using test::CheckRefused;
using test::kLineUnchecked;
using test::MakePng;
using test::PatternPng;
using test::PngSpec;
using test::ReadBytes;
using test::TempDir;
using test::WritePng;

// Returns a PNG chunk with its length and CRC.
std::string Chunk(const std::string& tag, const std::string& data) {
  std::string body = tag + data;
  const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size());
  auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                       static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  return be32(static_cast<std::uint32_t>(data.size())) + body +
         be32(static_cast<std::uint32_t>(crc));
}

TEST_CASE("PGM: binary 8-bit pixels, top row first", "[map][pgm]") {
  TempDir dir;
  const std::string path = dir.Write("a.pgm", std::string("P5\n2 2\n255\n") + "\x01\x02\x03\xff");
  const Result<Image> r = ReadImage(path);
  REQUIRE(r.ok());
  CHECK(r.value().width == 2);
  CHECK(r.value().height == 2);
  CHECK(r.value().channels == 1);
  CHECK(r.value().At(0, 0, 0) == 1);
  CHECK(r.value().At(1, 0, 0) == 2);
  CHECK(r.value().At(0, 1, 0) == 3);
  CHECK(r.value().At(1, 1, 0) == 255);
}

TEST_CASE("PGM: 16-bit and small maxvals scale to 0..255", "[map][pgm]") {
  TempDir dir;
  const Result<Image> r =
      ReadPgm(dir.Write("b.pgm", "P5 4 1 1000\n" + BigEndian16({0, 1000, 500, 2})));
  REQUIRE(r.ok());
  CHECK(r.value().pixels == std::vector<std::uint8_t>{0, 255, 128, 1});
  const Result<Image> a = ReadPgm(dir.Write("c.pgm", "P2\n2 1\n1\n1 0\n"));
  REQUIRE(a.ok());
  CHECK(a.value().pixels == std::vector<std::uint8_t>{255, 0});
}

TEST_CASE("PGM: malformed files are refused with the reason", "[map][pgm][errors]") {
  TempDir dir;
  CheckRefused(
      dir, "bad.pgm",
      {
          {"bad magic", "P7\n1 1\n255\n\x01", kLineUnchecked, "", "unrecognised"},
          {"text", "hello", kLineUnchecked, "", "unrecognised"},
          {"empty", "", kLineUnchecked, "", "empty"},
          {"truncated header", "P5\n4", kLineUnchecked, "height", "truncated header"},
          {"header letters", "P5\nfour 4 255\n", kLineUnchecked, "width", "not a decimal"},
          {"zero width", "P5\n0 4\n255\n", kLineUnchecked, "size", "at least one pixel"},
          {"absurd size", "P5\n100000 100000\n255\n\x01", kLineUnchecked, "size",
           "exceeds the limit"},
          {"absurd digits", "P5\n99999999999999999999 1\n255\n", kLineUnchecked, "width",
           "too large"},
          {"maxval 0", "P5\n1 1\n0\n\x00", kLineUnchecked, "maxval", "between 1 and 65535"},
          {"maxval too large", "P5\n1 1\n70000\n\x00\x00", kLineUnchecked, "maxval", "too large"},
          {"truncated pixels", "P5\n4 4\n255\n\x01\x02\x03", kLineUnchecked, "pixel data",
           "truncated"},
          {"truncated 16-bit", "P5\n2 1\n65535\n\x01\x02\x03", kLineUnchecked, "pixel data",
           "truncated"},
          {"16-bit over maxval", std::string("P5\n1 1\n1000\n\x10\x00", 15), kLineUnchecked,
           "pixel data", "exceeds maxval"},
          {"ascii truncated", "P2\n3 2\n255\n1 2 3 4 5", kLineUnchecked, "pixel data", "truncated"},
          {"ascii few values", "P2\n3 3\n255\n1 2 3 4 5 6 7 8        ", kLineUnchecked,
           "pixel data", "expected 9 values, found 8"},
          {"ascii over maxval", "P2\n2 1\n15\n3 16\n", kLineUnchecked, "pixel data",
           "pixel (1, 0) exceeds maxval"},
          {"ascii junk", "P2\n2 1\n255\n3 x\n", kLineUnchecked, "pixel data",
           "pixel (1, 0) is not a decimal"},
      },
      ReadImage);
  CheckMissingRefused(dir.File("none.pgm"), ReadImage);
}

TEST_CASE("PGM: ASCII errors carry the line number", "[map][pgm][errors]") {
  TempDir dir;
  const Result<Image> r = ReadImage(dir.Write("l.pgm", "P2\n# c\n2 2\n255\n1 2\n3 oops\n"));
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().line == 6);
}

TEST_CASE("PNG: gray, RGB and alpha keep their channels", "[map][png]") {
  TempDir dir;
  PngSpec spec = MakePng(2, 1, PNG_COLOR_TYPE_RGB_ALPHA, {1, 2, 3, 4, 5, 6, 7, 8});
  REQUIRE(WritePng(dir.File("rgba.png"), spec));
  const Result<Image> r = ReadImage(dir.File("rgba.png"));
  REQUIRE(r.ok());
  CHECK(r.value().channels == 4);
  CHECK(r.value().has_alpha());
  CHECK(r.value().pixels == std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 7, 8});

  spec.color_type = PNG_COLOR_TYPE_GRAY;
  spec.bit_depth = 4;
  spec.samples = {15, 5};
  REQUIRE(WritePng(dir.File("g4.png"), spec));
  const Result<Image> g = ReadImage(dir.File("g4.png"));
  REQUIRE(g.ok());
  CHECK(g.value().channels == 1);
  CHECK(g.value().pixels == std::vector<std::uint8_t>{255, 85});
}

TEST_CASE("PNG: truncated, corrupt and oversized files are refused", "[map][png][errors]") {
  TempDir dir;
  REQUIRE(WritePng(dir.File("good.png"), PatternPng(64, 64, PNG_COLOR_TYPE_GRAY, 37)));
  const std::string good = ReadBytes(dir.File("good.png"));
  REQUIRE(ReadImage(dir.File("good.png")).ok());

  const std::string signature = good.substr(0, 8);
  auto ihdr = [](std::uint32_t w, std::uint32_t h) {
    std::string d;
    for (std::uint32_t v : {w, h}) {
      d += std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                       static_cast<char>(v >> 8), static_cast<char>(v)};
    }
    return d + std::string("\x08\x00\x00\x00\x00", 5);
  };
  std::string corrupt = good;
  corrupt[good.size() / 2] ^= 0x55;  // inside IDAT: CRC or zlib error
  std::string bad_crc = good;
  bad_crc[29] ^= 0x01;  // IHDR CRC
  const std::pair<const char*, std::string> cases[] = {
      {"signature only", signature},
      {"cut in the header", good.substr(0, 20)},
      {"cut in the pixels", good.substr(0, good.size() / 2)},
      {"no IEND", good.substr(0, good.size() - 12)},
      {"corrupt data", corrupt},
      {"bad IHDR CRC", bad_crc},
      {"oversized", signature + Chunk("IHDR", ihdr(100000, 100000)) + Chunk("IEND", "")},
      {"zero width", signature + Chunk("IHDR", ihdr(0, 10)) + Chunk("IEND", "")},
  };
  for (const auto& [name, bytes] : cases) {
    INFO(name);
    const std::string path = dir.Write("bad.png", bytes);
    const Result<Image> r = ReadImage(path);
    REQUIRE_FALSE(r.ok());
    INFO(r.error().ToString());
    CHECK(r.error().file == path);
    CHECK(r.error().message.find("bad PNG") != std::string::npos);
    if (std::string(name) == "oversized") {
      CHECK(r.error().message.find("exceeds the limit") != std::string::npos);
    }
  }
}

TEST_CASE("Images: every truncation and byte flip fails cleanly", "[map][png][pgm][errors]") {
  TempDir dir;
  REQUIRE(WritePng(dir.File("p.png"), PatternPng(9, 7, PNG_COLOR_TYPE_RGB_ALPHA, 53)));
  const std::string png = ReadBytes(dir.File("p.png"));
  std::string pgm = "P5\n# c\n9 7\n255\n";
  for (int i = 0; i < 63; ++i) pgm.push_back(static_cast<char>(i * 4));
  for (const std::string& good : {png, pgm}) {
    REQUIRE(ReadImage(dir.Write("whole", good)).ok());
    for (std::size_t n = 0; n < good.size(); ++n) {
      INFO("prefix of " << n << " bytes");
      CHECK_FALSE(ReadImage(dir.Write("cut", good.substr(0, n))).ok());
    }
    // Flipped bytes must never crash; the result may be an error or an image.
    std::uint32_t seed = 12345;
    for (int trial = 0; trial < 300; ++trial) {
      std::string bad = good;
      seed = seed * 1664525u + 1013904223u;
      bad[seed % bad.size()] ^= static_cast<char>(1 + (seed >> 24) % 255);
      const Result<Image> r = ReadImage(dir.Write("flip", bad));
      if (r.ok()) {
        CHECK(r.value().pixels.size() ==
              static_cast<std::size_t>(r.value().width) * r.value().height * r.value().channels);
      }
    }
  }
}

}  // namespace
}  // namespace amloc
