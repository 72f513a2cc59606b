#include "engine/io/npy.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "engine/grid/belief.h"
#include "tests/support/files.h"
#include "tests/support/refusals.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::ReadBytes;
using test::TempDir;
using test::WriteBytes;

// Returns a .npy file with the given version and raw dict text (padded to 64 bytes
// with a final newline) followed by `data`.
std::string MakeNpy(int major, std::string dict, const std::string& data) {
  const std::size_t prefix = major == 1 ? 10 : 12;
  while ((prefix + dict.size() + 1) % 64 != 0) dict += ' ';
  dict += '\n';
  std::string out("\x93NUMPY", 6);
  out += static_cast<char>(major);
  out += '\0';
  std::size_t len = dict.size();
  for (std::size_t i = 0; i < prefix - 8; ++i, len >>= 8) out += static_cast<char>(len & 0xff);
  return out + dict + data;
}

// Returns a v1 header dictionary of `descr`, `fortran_order` and `shape`, as numpy writes it.
std::string Dict(const std::string& descr, const std::string& shape = "(2, 2)",
                 const std::string& fortran_order = "False") {
  return "{'descr': " + descr + ", 'fortran_order': " + fortran_order + ", 'shape': " + shape +
         ", }";
}

// Returns the bytes of `v` as float32 values.
std::string FloatBytes(const std::vector<float>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
}

TEST_CASE("npy header is the exact v1.0 byte layout numpy expects") {
  const std::string h = NpyHeader(NpyDtype::kFloat32, {2, 3, 4});
  REQUIRE(h.size() % 64 == 0);
  REQUIRE(h.size() == 128);  // 10 + 62-character dict does not fit in 64
  CHECK(h.compare(0, 6, "\x93NUMPY") == 0);
  CHECK(h[6] == '\x01');
  CHECK(h[7] == '\x00');
  const std::size_t len = static_cast<unsigned char>(h[8]) | static_cast<unsigned char>(h[9]) << 8;
  CHECK(len == h.size() - 10);
  const std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3, 4), }";
  CHECK(h.compare(10, dict.size(), dict) == 0);
  CHECK(h.back() == '\n');
  for (std::size_t i = 10 + dict.size(); i + 1 < h.size(); ++i) CHECK(h[i] == ' ');

  const std::string h1 = NpyHeader(NpyDtype::kUint8, {5});
  const std::string dict1 = "{'descr': '|u1', 'fortran_order': False, 'shape': (5,), }";
  CHECK(h1.size() == 128);  // 10 + 57 + '\n' = 68 > 64
  CHECK(h1.compare(10, dict1.size(), dict1) == 0);
  CHECK(NpyHeader(NpyDtype::kUint8, {}).size() % 64 == 0);
  CHECK(NpyHeader(NpyDtype::kUint16, {7, 9}).find("'descr': '<u2'") != std::string::npos);
  CHECK(NpyHeader(NpyDtype::kFloat32, {}).find("'shape': ()") != std::string::npos);
  CHECK(NpyShapeString({360, 100, 100}) == "(360, 100, 100)");
}

TEST_CASE("padded float32 array round-trips bit-exactly with the padding dropped") {
  TempDir dir;
  const GridGeometry g = GridGeometry::Create(0, 0, 0.1, 5, 3, 4).value();
  REQUIRE(g.row_stride() == 16);
  Belief b(g);
  // Padding holds NaN so that any leak into the file would show.
  for (std::size_t i = 0; i < g.padded_size(); ++i) b.data()[i] = std::nanf("");
  std::vector<float> expected;
  const float specials[] = {0.0f, -0.0f, 1e-45f, 1.17549435e-38f, 3.4028235e38f, 0.1f, 1.0f / 3};
  int k = 0;
  for (int it = 0; it < 4; ++it) {
    for (int iy = 0; iy < 3; ++iy) {
      for (int ix = 0; ix < 5; ++ix, ++k) {
        const float v = k < 7 ? specials[k] : static_cast<float>(k) * 0.37f;
        b.At(it, iy, ix) = v;
        expected.push_back(v);
      }
    }
  }
  const std::string path = dir.File("b.npy");
  REQUIRE(WriteNpyRows(path, b.data(), {4, 3, 5}, g.row_stride()).ok());
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));

  const std::string bytes = ReadBytes(path);
  const std::string header = NpyHeader(NpyDtype::kFloat32, {4, 3, 5});
  REQUIRE(bytes.size() == header.size() + 60 * sizeof(float));
  CHECK(bytes.compare(0, header.size(), header) == 0);
  CHECK(std::memcmp(bytes.data() + header.size(), expected.data(), 60 * sizeof(float)) == 0);

  Result<NpyArray<float>> back = ReadNpyFloat32(path);
  REQUIRE(back.ok());
  CHECK(back.value().shape == std::vector<std::int64_t>{4, 3, 5});
  REQUIRE(back.value().data.size() == 60);
  CHECK(std::memcmp(back.value().data.data(), expected.data(), 60 * sizeof(float)) == 0);
}

TEST_CASE("uint8 and uint16 arrays round-trip") {
  TempDir dir;
  std::vector<std::uint8_t> u8(2 * 3 * 32);
  for (std::size_t i = 0; i < u8.size(); ++i) u8[i] = static_cast<std::uint8_t>(i * 7);
  REQUIRE(WriteNpyRows(dir.File("d8.npy"), u8.data(), {2, 3, 20}, 32).ok());
  Result<NpyArray<std::uint8_t>> r8 = ReadNpyUint8(dir.File("d8.npy"));
  REQUIRE(r8.ok());
  CHECK(r8.value().shape == std::vector<std::int64_t>{2, 3, 20});
  for (int row = 0; row < 6; ++row) {
    for (int x = 0; x < 20; ++x) CHECK(r8.value().data[row * 20 + x] == u8[row * 32 + x]);
  }

  std::vector<std::uint16_t> u16 = {0, 1, 255, 256, 65535, 40000};
  REQUIRE(WriteNpy(dir.File("d16.npy"), u16.data(), {3, 2}).ok());
  Result<NpyArray<std::uint16_t>> r16 = ReadNpyUint16(dir.File("d16.npy"));
  REQUIRE(r16.ok());
  CHECK(r16.value().shape == std::vector<std::int64_t>{3, 2});
  CHECK(r16.value().data == u16);
  // Little-endian on disk: 256 is bytes 00 01.
  const std::string bytes = ReadBytes(dir.File("d16.npy"));
  const std::size_t offset = NpyHeader(NpyDtype::kUint16, {3, 2}).size();
  REQUIRE(bytes.size() == offset + 12);
  CHECK(bytes[offset + 6] == '\x00');
  CHECK(bytes[offset + 7] == '\x01');
}

TEST_CASE("float64 arrays round-trip exactly") {
  TempDir dir;
  const std::vector<double> values = {0.1, 1.0 / 3.0, 1e-300, 12345.678901234567};
  REQUIRE(WriteNpy(dir.File("d.npy"), values.data(), {2, 2}).ok());
  CHECK(ReadBytes(dir.File("d.npy")).find("'descr': '<f8'") != std::string::npos);
  Result<NpyArray<double>> back = ReadNpyFloat64(dir.File("d.npy"));
  REQUIRE(back.ok());
  CHECK(back.value().shape == std::vector<std::int64_t>{2, 2});
  CHECK(back.value().data == values);
  Result<NpyArray<float>> as_float = ReadNpyFloat32(dir.File("d.npy"));
  REQUIRE_FALSE(as_float.ok());
  CHECK(as_float.error().field == "descr");
}

TEST_CASE("npy reader accepts v2.0 and v3.0 headers and Python 2 longs") {
  TempDir dir;
  const std::string data = FloatBytes({1.5f, -2.0f, 3.25f});
  for (int major : {2, 3}) {
    const std::string path = dir.File("v" + std::to_string(major) + ".npy");
    WriteBytes(path, MakeNpy(major, Dict("'<f4'", "(3,)"), data));
    Result<NpyArray<float>> r = ReadNpyFloat32(path);
    REQUIRE(r.ok());
    CHECK(r.value().data == std::vector<float>{1.5f, -2.0f, 3.25f});
  }
  const std::string path = dir.File("py2.npy");
  WriteBytes(path,
             MakeNpy(1, "{'shape': (1L, 3L), \"descr\": '<f4', 'fortran_order': False}", data));
  Result<NpyArray<float>> r = ReadNpyFloat32(path);
  REQUIRE(r.ok());
  CHECK(r.value().shape == std::vector<std::int64_t>{1, 3});
}

TEST_CASE("malformed npy files give errors naming the file and the field") {
  TempDir dir;
  const std::string data = FloatBytes({1, 2, 3, 4});
  const std::string npy = MakeNpy(1, Dict("'<f4'"), data);
  std::string bad_magic = npy;
  bad_magic[1] = 'X';
  std::string bad_version = npy;
  bad_version[6] = '\x04';
  test::CheckRefused(
      dir, "bad.npy",
      {
          {"bad magic", bad_magic, 0, "magic", "not a .npy"},
          {"empty file", "", 0, "magic", "not a .npy"},
          {"version 4", bad_version, 0, "version", "4.0"},
          {"header past the end", npy.substr(0, 40), 0, "header_len", "past the end"},
          {"truncated data", npy.substr(0, npy.size() - 3), 0, "data", "truncated"},
          {"trailing data", npy + "xx", 0, "data", "over-long"},
          {"float64", MakeNpy(1, Dict("'<f8'"), data), 0, "descr", "'<f8'"},
          {"big-endian", MakeNpy(1, Dict("'>f4'"), data), 0, "descr", "big-endian"},
          {"fortran order", MakeNpy(1, Dict("'<f4'", "(2, 2)", "True"), data), 0, "fortran_order",
           "Fortran"},
          {"structured", MakeNpy(1, Dict("[('a', '<f4')]", "(2,)"), data), 0, "descr",
           "structured"},
          {"missing shape", MakeNpy(1, "{'descr': '<f4', 'fortran_order': False, }", data), 0,
           "shape", "missing"},
          {"bad shape", MakeNpy(1, Dict("'<f4'", "(2, x)"), data), 0, "shape", "integer"},
          {"negative shape", MakeNpy(1, Dict("'<f4'", "(-2, 2)"), data), 0, "shape", "integer"},
          {"unknown key",
           MakeNpy(1, "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2), 'x': 1}", data), 0,
           "x", "unexpected"},
          {"uint8 read as float", MakeNpy(1, Dict("'|u1'"), "abcd"), 0, "descr", "expected '<f4'"},
      },
      ReadNpyFloat32);
  Result<NpyArray<float>> missing = ReadNpyFloat32(dir.File("none.npy"));
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().file == dir.File("none.npy"));
}

TEST_CASE("npy writer reports unwritable paths and bad strides without leaving files") {
  TempDir dir;
  const float v[4] = {1, 2, 3, 4};
  const std::string path = dir.File("missing_dir/x.npy");
  Status s = WriteNpy(path, v, {4});
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().file == path);
  Status stride = WriteNpyRows(dir.File("s.npy"), v, {2, 2}, 1);
  REQUIRE_FALSE(stride.ok());
  CHECK(stride.error().field == "row_stride");
  CHECK_FALSE(std::filesystem::exists(dir.File("s.npy")));
  CHECK_FALSE(std::filesystem::exists(dir.File("s.npy.tmp")));
}

}  // namespace
}  // namespace amloc
