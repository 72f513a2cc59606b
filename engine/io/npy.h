// NumPy .npy files (format version 1.0 written; 1.0, 2.0 and 3.0 read), the
// array format of beliefs and sensor-model tables: little-endian, C order.
// See https://numpy.org/doc/stable/reference/generated/numpy.lib.format.html.
#ifndef AMLOC_ENGINE_IO_NPY_H_
#define AMLOC_ENGINE_IO_NPY_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/common/status.h"

namespace amloc {

// Element types supported on disk: '<f4', '|u1', '<u2', '<f8'.
enum class NpyDtype { kFloat32, kUint8, kUint16, kFloat64 };

// Returns the NumPy type string of `dtype` ("<f4", "|u1", "<u2", "<f8").
const char* NpyDescr(NpyDtype dtype);
// Returns the size in bytes of one element of `dtype`.
std::size_t NpyItemSize(NpyDtype dtype);

// Returns the complete v1.0 header (magic, version, length, dict, padding, '\n')
// for an array of `dtype` and `shape`; its length is a multiple of 64 bytes.
std::string NpyHeader(NpyDtype dtype, const std::vector<std::int64_t>& shape);

// Writes a C-order array of `shape` whose rows (runs along the last axis) lie
// `row_stride` elements apart in memory; the padding after each row is dropped,
// so the file holds the plain array. `row_stride` must be ≥ the last dimension.
// A padded belief [θ][y][x] is written with shape (nθ, ny, nx), row_stride
// = geometry.row_stride(). The file is written atomically (`path`.tmp, rename).
Status WriteNpyRows(const std::string& path, const float* data,
                    const std::vector<std::int64_t>& shape, std::size_t row_stride);
Status WriteNpyRows(const std::string& path, const std::uint8_t* data,
                    const std::vector<std::int64_t>& shape, std::size_t row_stride);
Status WriteNpyRows(const std::string& path, const std::uint16_t* data,
                    const std::vector<std::int64_t>& shape, std::size_t row_stride);

// Returns the bytes of the .npy file WriteNpyRows writes for the same array (for
// an archive member); `shape` must be valid and `row_stride` ≥ its last dimension.
std::string NpyBytes(NpyDtype dtype, const std::vector<std::int64_t>& shape, const void* data,
                     std::size_t row_stride);

// Writes a contiguous C-order array of `shape` (atomically).
Status WriteNpy(const std::string& path, const float* data, const std::vector<std::int64_t>& shape);
Status WriteNpy(const std::string& path, const std::uint8_t* data,
                const std::vector<std::int64_t>& shape);
Status WriteNpy(const std::string& path, const std::uint16_t* data,
                const std::vector<std::int64_t>& shape);
Status WriteNpy(const std::string& path, const double* data,
                const std::vector<std::int64_t>& shape);

// A .npy array read back: its shape and its elements in C order.
template <typename T>
struct NpyArray {
  std::vector<std::int64_t> shape;
  std::vector<T> data;
};

// What a .npy header declares.
struct NpyHeaderInfo {
  int major_version = 1;
  NpyDtype dtype = NpyDtype::kFloat32;
  std::vector<std::int64_t> shape;
  std::size_t data_offset = 0;  // bytes before the first element
  std::size_t elements = 0;     // product of the shape (1 for a 0-d array)
};

// Returns the header parsed from the start of a .npy file, `bytes` (at least the
// whole header); errors name `file` and the field at fault (magic, version,
// header_len, descr, fortran_order, shape). Big-endian, Fortran-order and other
// dtypes than the four supported are refused.
Result<NpyHeaderInfo> ParseNpyHeader(const std::string& bytes, const std::string& file);

// Returns the array in the .npy file `path`, which must hold '<f4' (resp. '|u1',
// '<u2', '<f8') data; errors name the file and the field at fault ("data" for a
// truncated or over-long payload).
Result<NpyArray<float>> ReadNpyFloat32(const std::string& path);
Result<NpyArray<std::uint8_t>> ReadNpyUint8(const std::string& path);
Result<NpyArray<std::uint16_t>> ReadNpyUint16(const std::string& path);
Result<NpyArray<double>> ReadNpyFloat64(const std::string& path);

// Returns the shape as NumPy prints it, e.g. "(360, 100, 100)" or "(5,)".
std::string NpyShapeString(const std::vector<std::int64_t>& shape);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_NPY_H_
