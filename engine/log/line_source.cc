// Line sources over files: plain text through stdio, gzip through zlib. Lines
// may be of any length; "\r\n" and "\n" both end a line, and a last line
// without an end-of-line is still returned.
#include <zlib.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/log/log_reader.h"

namespace amloc {
namespace {

constexpr std::size_t kChunkBytes = 1 << 16;

// Splits the bytes that ReadChunk() delivers into lines.
class ChunkedLineSource : public LineSource {
 public:
  explicit ChunkedLineSource(std::string name) : name_(std::move(name)), buffer_(kChunkBytes) {}

  std::optional<std::string> NextLine() override {
    std::string line;
    bool got_any = false;
    while (true) {
      if (begin_ == end_) {
        if (at_end_) break;
        const std::int64_t n = ReadChunk(buffer_.data(), buffer_.size());
        if (n <= 0) {  // end of data, or a read error: what was read stands
          at_end_ = true;
          break;
        }
        begin_ = 0;
        end_ = static_cast<std::size_t>(n);
      }
      const char* start = buffer_.data() + begin_;
      const auto* newline = static_cast<const char*>(std::memchr(start, '\n', end_ - begin_));
      got_any = true;
      if (newline != nullptr) {
        line.append(start, newline);
        begin_ += static_cast<std::size_t>(newline - start) + 1;
        return StripCarriageReturn(std::move(line));
      }
      line.append(start, end_ - begin_);
      begin_ = end_;
    }
    if (!got_any || line.empty()) return std::nullopt;
    return StripCarriageReturn(std::move(line));
  }

  const std::string& name() const override { return name_; }

 protected:
  // Reads up to `size` bytes into `data`; returns the count, 0 at the end, < 0 on error.
  virtual std::int64_t ReadChunk(char* data, std::size_t size) = 0;

 private:
  static std::string StripCarriageReturn(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
  }

  std::string name_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  bool at_end_ = false;
};

// A plain text file.
class PlainFileLineSource : public ChunkedLineSource {
 public:
  PlainFileLineSource(std::string name, std::FILE* file)
      : ChunkedLineSource(std::move(name)), file_(file) {}
  ~PlainFileLineSource() override { std::fclose(file_); }
  PlainFileLineSource(const PlainFileLineSource&) = delete;
  PlainFileLineSource& operator=(const PlainFileLineSource&) = delete;

 protected:
  std::int64_t ReadChunk(char* data, std::size_t size) override {
    const std::size_t n = std::fread(data, 1, size, file_);
    if (n == 0 && std::ferror(file_)) return -1;
    return static_cast<std::int64_t>(n);
  }

 private:
  std::FILE* file_;
};

// A gzip-compressed file (several concatenated members are read as one).
class GzipLineSource : public ChunkedLineSource {
 public:
  GzipLineSource(std::string name, gzFile file) : ChunkedLineSource(std::move(name)), file_(file) {}
  ~GzipLineSource() override { gzclose(file_); }
  GzipLineSource(const GzipLineSource&) = delete;
  GzipLineSource& operator=(const GzipLineSource&) = delete;

 protected:
  std::int64_t ReadChunk(char* data, std::size_t size) override {
    // A truncated or corrupt stream ends the data after what could be decoded.
    return gzread(file_, data, static_cast<unsigned>(size));
  }

 private:
  gzFile file_;
};

}  // namespace

Result<std::unique_ptr<LineSource>> OpenLineSource(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    return MakeError(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
  }
  unsigned char magic[2] = {0, 0};
  const std::size_t got = std::fread(magic, 1, 2, file);
  if (got < 2 && std::ferror(file)) {
    const int error = errno;
    std::fclose(file);
    return MakeError(path, 0, "", std::string("cannot read: ") + std::strerror(error));
  }
  if (got == 2 && magic[0] == 0x1f && magic[1] == 0x8b) {
    std::fclose(file);
    gzFile gz = gzopen(path.c_str(), "rb");
    if (gz == nullptr) {
      return MakeError(path, 0, "", std::string("cannot open as gzip: ") + std::strerror(errno));
    }
    gzbuffer(gz, kChunkBytes);
    return std::unique_ptr<LineSource>(std::make_unique<GzipLineSource>(path, gz));
  }
  std::rewind(file);
  return std::unique_ptr<LineSource>(std::make_unique<PlainFileLineSource>(path, file));
}

}  // namespace amloc
