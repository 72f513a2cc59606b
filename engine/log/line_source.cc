// Line sources over files: plain text through read(2) (pipes and FIFOs too), gzip
// through zlib (regular files only). Lines may be of any length; "\r\n" and "\n"
// both end a line, and a last line without an end-of-line is still returned.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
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

// A plain text file, read with read(2) so that a pipe or FIFO delivers each line
// as soon as it arrives; `prefix` holds the bytes already read to sniff the format.
class PlainFileLineSource : public ChunkedLineSource {
 public:
  PlainFileLineSource(std::string name, int fd, std::string prefix)
      : ChunkedLineSource(std::move(name)), fd_(fd), prefix_(std::move(prefix)) {}
  ~PlainFileLineSource() override { ::close(fd_); }
  PlainFileLineSource(const PlainFileLineSource&) = delete;
  PlainFileLineSource& operator=(const PlainFileLineSource&) = delete;

 protected:
  std::int64_t ReadChunk(char* data, std::size_t size) override {
    if (!prefix_.empty()) {
      const std::size_t n = std::min(size, prefix_.size());
      std::memcpy(data, prefix_.data(), n);
      prefix_.erase(0, n);
      return static_cast<std::int64_t>(n);
    }
    // A signal (SIGINT, SIGTERM) while waiting on a pipe ends the data (EINTR).
    return static_cast<std::int64_t>(::read(fd_, data, size));
  }

 private:
  int fd_;
  std::string prefix_;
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
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    return MakeError(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
  }
  // Sniff the gzip magic. The bytes are kept rather than re-read: a pipe cannot rewind.
  char magic[2];
  std::size_t got = 0;
  while (got < sizeof(magic)) {
    const ssize_t n = ::read(fd, magic + got, sizeof(magic) - got);
    if (n == 0) break;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      return MakeError(path, 0, "", std::string("cannot read: ") + std::strerror(error));
    }
    got += static_cast<std::size_t>(n);
  }
  if (got == 2 && static_cast<unsigned char>(magic[0]) == 0x1f &&
      static_cast<unsigned char>(magic[1]) == 0x8b) {
    struct stat info {};
    const bool regular = ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode);
    ::close(fd);
    if (!regular) {
      return MakeError(path, 0, "",
                       "a gzip log must be a regular file; decompress it into the pipe instead");
    }
    gzFile gz = gzopen(path.c_str(), "rb");
    if (gz == nullptr) {
      return MakeError(path, 0, "", std::string("cannot open as gzip: ") + std::strerror(errno));
    }
    gzbuffer(gz, kChunkBytes);
    return std::unique_ptr<LineSource>(std::make_unique<GzipLineSource>(path, gz));
  }
  return std::unique_ptr<LineSource>(
      std::make_unique<PlainFileLineSource>(path, fd, std::string(magic, got)));
}

}  // namespace amloc
