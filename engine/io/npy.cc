#include "engine/io/npy.h"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>

#include "engine/common/enum_names.h"
#include "engine/io/atomic_file.h"

namespace amloc {

#if defined(__BYTE_ORDER__)
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "npy I/O copies memory as is and assumes a little-endian host");
#endif

namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kMagicSize = 6;
constexpr std::size_t kAlign = 64;  // numpy aligns the data to 64 bytes

// Multiplies the dimensions; false on a negative dimension or overflow.
bool ShapeElements(const std::vector<std::int64_t>& shape, std::size_t* elements) {
  std::size_t n = 1;
  for (std::int64_t d : shape) {
    if (d < 0) return false;
    if (d != 0 && n > std::numeric_limits<std::size_t>::max() / static_cast<std::size_t>(d)) {
      return false;
    }
    n *= static_cast<std::size_t>(d);
  }
  *elements = n;
  return true;
}

Status WriteRowsImpl(const std::string& path, NpyDtype dtype, const void* data,
                     const std::vector<std::int64_t>& shape, std::size_t row_stride) {
  std::size_t elements = 0;
  if (!ShapeElements(shape, &elements)) {
    return MakeError(path, 0, "shape", "invalid shape " + NpyShapeString(shape));
  }
  const std::size_t row_len = shape.empty() ? 1 : static_cast<std::size_t>(shape.back());
  if (row_stride < row_len) {
    return MakeError(path, 0, "row_stride",
                     "row stride " + std::to_string(row_stride) + " is shorter than a row of " +
                         std::to_string(row_len));
  }
  const std::size_t rows = row_len == 0 ? 0 : elements / row_len;
  if (rows > 0 && data == nullptr) return MakeError(path, 0, "data", "null data pointer");
  const std::size_t item = NpyItemSize(dtype);
  const std::string header = NpyHeader(dtype, shape);
  return WriteFileAtomically(path, [&](std::FILE* f) -> Status {
    if (std::fwrite(header.data(), 1, header.size(), f) != header.size()) {
      return MakeError(path, 0, "", std::string("write failed: ") + std::strerror(errno));
    }
    const auto* bytes = static_cast<const unsigned char*>(data);
    if (row_stride == row_len && rows > 0) {  // contiguous: one write
      if (std::fwrite(bytes, item, elements, f) != elements) {
        return MakeError(path, 0, "", std::string("write failed: ") + std::strerror(errno));
      }
      return Status();
    }
    for (std::size_t r = 0; r < rows; ++r) {
      if (std::fwrite(bytes + r * row_stride * item, item, row_len, f) != row_len) {
        return MakeError(path, 0, "", std::string("write failed: ") + std::strerror(errno));
      }
    }
    return Status();
  });
}

// A cursor over the header dict text, a Python literal such as
// {'descr': '<f4', 'fortran_order': False, 'shape': (3, 4), }.
class DictParser {
 public:
  DictParser(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  Result<NpyHeaderInfo> Parse(NpyHeaderInfo info) {
    bool have_descr = false, have_order = false, have_shape = false;
    SkipSpace();
    if (!Eat('{')) return Fail("header", "dict does not start with '{'");
    while (true) {
      SkipSpace();
      if (Eat('}')) break;
      std::string key;
      if (!ParseString(&key)) return Fail("header", "expected a quoted key at offset " + Pos());
      SkipSpace();
      // An unexpected key is the field at fault; an empty one is reported at the header.
      const std::string field = key.empty() ? "header" : key;
      if (!Eat(':')) return Fail(field, "expected ':' after the key '" + key + "'");
      SkipSpace();
      if (key == "descr") {
        if (Peek() == '[') return Fail("descr", "structured dtypes are not supported");
        std::string descr;
        if (!ParseString(&descr)) return Fail("descr", "expected a quoted type string");
        Result<NpyDtype> dtype = DtypeOf(descr);
        if (!dtype.ok()) return dtype.error();
        info.dtype = dtype.value();
        have_descr = true;
      } else if (key == "fortran_order") {
        if (EatWord("False")) {
        } else if (EatWord("True")) {
          return Fail("fortran_order", "Fortran-order arrays are not supported");
        } else {
          return Fail("fortran_order", "expected True or False");
        }
        have_order = true;
      } else if (key == "shape") {
        Status s = ParseShape(&info.shape);
        if (!s.ok()) return s.error();
        have_shape = true;
      } else {
        return Fail(field, "unexpected key '" + key + "' in the header");
      }
      SkipSpace();
      if (Eat(',')) continue;
      SkipSpace();
      if (Eat('}')) break;
      return Fail("header", "expected ',' or '}' at offset " + Pos());
    }
    if (!have_descr) return Fail("descr", "missing from the header");
    if (!have_order) return Fail("fortran_order", "missing from the header");
    if (!have_shape) return Fail("shape", "missing from the header");
    if (!ShapeElements(info.shape, &info.elements)) {
      return Fail("shape", "too many elements in " + NpyShapeString(info.shape));
    }
    return info;
  }

 private:
  Error Fail(const std::string& field, const std::string& message) const {
    return MakeError(file_, 0, field, message);
  }
  std::string Pos() const { return std::to_string(pos_); }
  char Peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  bool Eat(char c) {
    if (Peek() != c) return false;
    ++pos_;
    return true;
  }
  bool EatWord(const char* word) {
    const std::size_t n = std::strlen(word);
    if (text_.compare(pos_, n, word) != 0) return false;
    pos_ += n;
    return true;
  }
  void SkipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool ParseString(std::string* out) {
    const char quote = Peek();
    if (quote != '\'' && quote != '"') return false;
    const std::size_t end = text_.find(quote, pos_ + 1);
    if (end == std::string::npos) return false;
    *out = text_.substr(pos_ + 1, end - pos_ - 1);
    pos_ = end + 1;
    return true;
  }
  Status ParseShape(std::vector<std::int64_t>* shape) {
    shape->clear();
    if (!Eat('(')) return Fail("shape", "expected a tuple");
    while (true) {
      SkipSpace();
      if (Eat(')')) return Status();
      if (!std::isdigit(static_cast<unsigned char>(Peek()))) {
        return Fail("shape", "expected a non-negative integer at offset " + Pos());
      }
      std::int64_t d = 0;
      while (std::isdigit(static_cast<unsigned char>(Peek()))) {
        if (d > (std::numeric_limits<std::int64_t>::max() - 9) / 10) {
          return Fail("shape", "dimension too large");
        }
        d = d * 10 + (text_[pos_++] - '0');
      }
      Eat('L');  // Python 2 long suffix
      shape->push_back(d);
      SkipSpace();
      if (Eat(',')) continue;
      SkipSpace();
      if (Eat(')')) return Status();
      return Fail("shape", "expected ',' or ')' at offset " + Pos());
    }
  }
  Result<NpyDtype> DtypeOf(const std::string& descr) const {
    if (descr == "<f4") return NpyDtype::kFloat32;
    if (descr == "|u1" || descr == "<u1" || descr == "u1") return NpyDtype::kUint8;
    if (descr == "<u2") return NpyDtype::kUint16;
    if (descr == "<f8") return NpyDtype::kFloat64;
    if (!descr.empty() && descr[0] == '>') {
      return Fail("descr", "big-endian type '" + descr +
                               "' is not supported (need '<f4', '|u1', "
                               "'<u2' or '<f8')");
    }
    return Fail("descr", "unsupported type '" + descr + "' (need '<f4', '|u1', '<u2' or '<f8')");
  }

  const std::string& text_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

// Reads the fixed prefix: returns the prefix size and the header length.
Status ParsePrefix(const std::string& bytes, const std::string& file, int* major,
                   std::size_t* prefix, std::size_t* header_len) {
  if (bytes.size() < kMagicSize || bytes.compare(0, kMagicSize, kMagic, kMagicSize) != 0) {
    return MakeError(file, 0, "magic", "not a .npy file (missing \\x93NUMPY magic)");
  }
  if (bytes.size() < 8) return MakeError(file, 0, "version", "file ends inside the header");
  const int maj = static_cast<unsigned char>(bytes[6]);
  const int min = static_cast<unsigned char>(bytes[7]);
  if (maj < 1 || maj > 3 || min != 0) {
    return MakeError(file, 0, "version",
                     "unsupported format version " + std::to_string(maj) + "." +
                         std::to_string(min) + " (need 1.0, 2.0 or 3.0)");
  }
  *major = maj;
  *prefix = maj == 1 ? 10 : 12;
  if (bytes.size() < *prefix)
    return MakeError(file, 0, "header_len", "file ends inside the header");
  std::size_t len = 0;
  for (std::size_t i = *prefix; i-- > 8;) len = len * 256 + static_cast<unsigned char>(bytes[i]);
  *header_len = len;
  return Status();
}

template <typename T>
Result<NpyArray<T>> ReadNpyImpl(const std::string& path, NpyDtype want) {
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Closer> f(std::fopen(path.c_str(), "rb"));
  if (!f) return MakeError(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
  std::error_code ec;
  const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
  if (ec) return MakeError(path, 0, "", "cannot read the size: " + ec.message());

  std::string bytes(12, '\0');
  bytes.resize(std::fread(&bytes[0], 1, bytes.size(), f.get()));
  int major = 0;
  std::size_t prefix = 0, header_len = 0;
  Status s = ParsePrefix(bytes, path, &major, &prefix, &header_len);
  if (!s.ok()) return s.error();
  if (prefix + header_len > file_size) {
    return MakeError(path, 0, "header_len",
                     "header of " + std::to_string(header_len) +
                         " bytes runs past the end of the "
                         "file (" +
                         std::to_string(file_size) + " bytes)");
  }
  const std::size_t have = bytes.size();
  bytes.resize(prefix + header_len);
  if (bytes.size() > have &&
      std::fread(&bytes[have], 1, bytes.size() - have, f.get()) != bytes.size() - have) {
    return MakeError(path, 0, "header_len", "file ends inside the header");
  }
  Result<NpyHeaderInfo> info = ParseNpyHeader(bytes, path);
  if (!info.ok()) return info.error();
  const NpyHeaderInfo& h = info.value();
  if (h.dtype != want) {
    return MakeError(
        path, 0, "descr",
        std::string("array holds '") + NpyDescr(h.dtype) + "', expected '" + NpyDescr(want) + "'");
  }
  const std::uintmax_t payload = file_size - h.data_offset;
  const bool truncated = h.elements > payload / sizeof(T);
  if (truncated || payload != h.elements * sizeof(T)) {
    const bool huge = h.elements > std::numeric_limits<std::size_t>::max() / sizeof(T);
    const std::string needed = huge ? "over 2^64" : std::to_string(h.elements * sizeof(T));
    return MakeError(path, 0, "data",
                     std::string(truncated ? "truncated" : "over-long") + ": shape " +
                         NpyShapeString(h.shape) + " needs " + needed +
                         " bytes of data, the file has " + std::to_string(payload));
  }
  NpyArray<T> out;
  out.shape = h.shape;
  out.data.resize(h.elements);
  if (h.elements > 0 && std::fread(out.data.data(), sizeof(T), h.elements, f.get()) != h.elements) {
    return MakeError(path, 0, "data", "read failed or truncated");
  }
  return out;
}

}  // namespace

const char* NpyDescr(NpyDtype dtype) {
  static constexpr EnumName<NpyDtype> kDescrs[] = {{NpyDtype::kFloat32, "<f4"},
                                                   {NpyDtype::kUint8, "|u1"},
                                                   {NpyDtype::kUint16, "<u2"},
                                                   {NpyDtype::kFloat64, "<f8"}};
  return NameOf(dtype, kDescrs);
}

std::size_t NpyItemSize(NpyDtype dtype) {
  switch (dtype) {
    case NpyDtype::kFloat32:
      return 4;
    case NpyDtype::kUint8:
      return 1;
    case NpyDtype::kUint16:
      return 2;
    case NpyDtype::kFloat64:
      return 8;
  }
  return 0;
}

std::string NpyShapeString(const std::vector<std::int64_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i > 0) s += ", ";
    s += std::to_string(shape[i]);
  }
  if (shape.size() == 1) s += ",";
  return s + ")";
}

std::string NpyHeader(NpyDtype dtype, const std::vector<std::int64_t>& shape) {
  std::string dict = std::string("{'descr': '") + NpyDescr(dtype) +
                     "', 'fortran_order': False, 'shape': " + NpyShapeString(shape) + ", }";
  const std::size_t unpadded = 10 + dict.size() + 1;  // prefix + dict + '\n'
  dict.append((kAlign - unpadded % kAlign) % kAlign, ' ');
  dict += '\n';
  const std::size_t len = dict.size();  // < 65536 for any realistic rank
  std::string out(kMagic, kMagicSize);
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(len & 0xff);
  out += static_cast<char>((len >> 8) & 0xff);
  return out + dict;
}

Result<NpyHeaderInfo> ParseNpyHeader(const std::string& bytes, const std::string& file) {
  NpyHeaderInfo info;
  std::size_t prefix = 0, header_len = 0;
  Status s = ParsePrefix(bytes, file, &info.major_version, &prefix, &header_len);
  if (!s.ok()) return s.error();
  if (bytes.size() < prefix + header_len) {
    return MakeError(file, 0, "header_len", "file ends inside the header");
  }
  info.data_offset = prefix + header_len;
  const std::string dict = bytes.substr(prefix, header_len);
  if (dict.empty() || dict.back() != '\n') {
    return MakeError(file, 0, "header", "header does not end with a newline");
  }
  return DictParser(dict, file).Parse(std::move(info));
}

std::string NpyBytes(NpyDtype dtype, const std::vector<std::int64_t>& shape, const void* data,
                     std::size_t row_stride) {
  std::size_t elements = 0;
  ShapeElements(shape, &elements);
  const std::size_t row_len = shape.empty() ? 1 : static_cast<std::size_t>(shape.back());
  const std::size_t rows = row_len == 0 ? 0 : elements / row_len;
  const std::size_t item = NpyItemSize(dtype);
  std::string bytes = NpyHeader(dtype, shape);
  bytes.reserve(bytes.size() + elements * item);
  const auto* in = static_cast<const char*>(data);
  for (std::size_t r = 0; r < rows; ++r) bytes.append(in + r * row_stride * item, row_len * item);
  return bytes;
}

Status WriteNpyRows(const std::string& path, const float* data,
                    const std::vector<std::int64_t>& shape, std::size_t row_stride) {
  return WriteRowsImpl(path, NpyDtype::kFloat32, data, shape, row_stride);
}
Status WriteNpyRows(const std::string& path, const std::uint8_t* data,
                    const std::vector<std::int64_t>& shape, std::size_t row_stride) {
  return WriteRowsImpl(path, NpyDtype::kUint8, data, shape, row_stride);
}
Status WriteNpyRows(const std::string& path, const std::uint16_t* data,
                    const std::vector<std::int64_t>& shape, std::size_t row_stride) {
  return WriteRowsImpl(path, NpyDtype::kUint16, data, shape, row_stride);
}

namespace {
std::size_t LastDim(const std::vector<std::int64_t>& shape) {
  return shape.empty() || shape.back() < 0 ? 1 : static_cast<std::size_t>(shape.back());
}
}  // namespace

Status WriteNpy(const std::string& path, const float* data,
                const std::vector<std::int64_t>& shape) {
  return WriteRowsImpl(path, NpyDtype::kFloat32, data, shape, LastDim(shape));
}
Status WriteNpy(const std::string& path, const std::uint8_t* data,
                const std::vector<std::int64_t>& shape) {
  return WriteRowsImpl(path, NpyDtype::kUint8, data, shape, LastDim(shape));
}
Status WriteNpy(const std::string& path, const std::uint16_t* data,
                const std::vector<std::int64_t>& shape) {
  return WriteRowsImpl(path, NpyDtype::kUint16, data, shape, LastDim(shape));
}
Status WriteNpy(const std::string& path, const double* data,
                const std::vector<std::int64_t>& shape) {
  return WriteRowsImpl(path, NpyDtype::kFloat64, data, shape, LastDim(shape));
}

Result<NpyArray<float>> ReadNpyFloat32(const std::string& path) {
  return ReadNpyImpl<float>(path, NpyDtype::kFloat32);
}
Result<NpyArray<std::uint8_t>> ReadNpyUint8(const std::string& path) {
  return ReadNpyImpl<std::uint8_t>(path, NpyDtype::kUint8);
}
Result<NpyArray<std::uint16_t>> ReadNpyUint16(const std::string& path) {
  return ReadNpyImpl<std::uint16_t>(path, NpyDtype::kUint16);
}
Result<NpyArray<double>> ReadNpyFloat64(const std::string& path) {
  return ReadNpyImpl<double>(path, NpyDtype::kFloat64);
}

}  // namespace amloc
