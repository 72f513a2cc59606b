// Line sources over files: plain text through read(2) (pipes and FIFOs too), gzip
// through zlib (regular files only). "\r\n" and "\n" both end a line, and a last
// line without an end-of-line is still returned. A read error, a gzip stream that
// ends mid-member and an over-long line end the lines and set status().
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
  ChunkedLineSource(std::string name, std::size_t max_line_bytes)
      : name_(std::move(name)), max_line_bytes_(max_line_bytes), buffer_(kChunkBytes) {}

  std::optional<std::string> NextLine() override {
    if (!status_.ok()) return std::nullopt;
    std::string line;
    bool got_any = false;
    while (true) {
      if (begin_ == end_) {
        if (at_end_) break;
        const std::int64_t n = ReadChunk(buffer_.data(), buffer_.size());
        if (n <= 0) {  // end of data, or a read error: what was read stands
          at_end_ = true;
          if (n < 0) {
            // The partial line is dropped: it may be cut anywhere.
            return Fail(ReadError());
          }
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
        if (line.size() > max_line_bytes_) return TooLong();
        ++lines_;
        return StripCarriageReturn(std::move(line));
      }
      line.append(start, end_ - begin_);
      begin_ = end_;
      // A line that never ends must not fill the memory before it does.
      if (line.size() > max_line_bytes_) return TooLong();
    }
    if (!got_any || line.empty()) return std::nullopt;
    ++lines_;
    return StripCarriageReturn(std::move(line));
  }

  const std::string& name() const override { return name_; }

 protected:
  // Reads up to `size` bytes into `data`; returns the count, 0 at the end, < 0 on error.
  virtual std::int64_t ReadChunk(char* data, std::size_t size) = 0;
  // Returns what went wrong after ReadChunk returned < 0.
  virtual std::string ReadError() const = 0;

 private:
  std::optional<std::string> TooLong() {
    return Fail("line longer than " + std::to_string(max_line_bytes_) + " bytes");
  }
  // Ends the lines with `message` about the line after the last one returned.
  std::optional<std::string> Fail(const std::string& message) {
    at_end_ = true;
    status_ = MakeError(name_, static_cast<int>(lines_ + 1), "", message);
    return std::nullopt;
  }

  static std::string StripCarriageReturn(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
  }

  std::string name_;
  std::size_t max_line_bytes_;
  std::int64_t lines_ = 0;  // lines returned so far
  std::vector<char> buffer_;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  bool at_end_ = false;
};

// A plain text file, read with read(2) so that a pipe or FIFO delivers each line
// as soon as it arrives; `prefix` holds the bytes already read to sniff the format.
class PlainFileLineSource : public ChunkedLineSource {
 public:
  PlainFileLineSource(std::string name, std::size_t max_line_bytes, int fd, std::string prefix)
      : ChunkedLineSource(std::move(name), max_line_bytes), fd_(fd), prefix_(std::move(prefix)) {}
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
    // A signal (SIGINT, SIGTERM) while waiting on a pipe ends the data (EINTR):
    // the run stops there as asked, so that is a clean end.
    const ssize_t n = ::read(fd_, data, size);
    if (n < 0 && errno == EINTR) return 0;
    if (n < 0) error_ = errno;
    return static_cast<std::int64_t>(n);
  }
  std::string ReadError() const override {
    return std::string("read failed: ") + std::strerror(error_);
  }

 private:
  int fd_;
  std::string prefix_;
  int error_ = 0;
};

// A gzip-compressed file (several concatenated members are read as one).
class GzipLineSource : public ChunkedLineSource {
 public:
  GzipLineSource(std::string name, std::size_t max_line_bytes, gzFile file)
      : ChunkedLineSource(std::move(name), max_line_bytes), file_(file) {}
  ~GzipLineSource() override { gzclose(file_); }
  GzipLineSource(const GzipLineSource&) = delete;
  GzipLineSource& operator=(const GzipLineSource&) = delete;

 protected:
  std::int64_t ReadChunk(char* data, std::size_t size) override {
    // A truncated or corrupt stream ends the data after what could be decoded;
    // zlib says which through gzerror once gzread has returned short.
    if (truncated_) return -1;
    const int n = gzread(file_, data, static_cast<unsigned>(size));
    if (n < 0) return n;
    int code = Z_OK;
    gzerror(file_, &code);
    // Z_BUF_ERROR: the file ends in the middle of a gzip member. The lines decoded
    // before the cut are delivered; the cut one is dropped with the error.
    if (code == Z_BUF_ERROR) truncated_ = true;
    return n > 0 ? n : (truncated_ ? -1 : 0);
  }
  std::string ReadError() const override {
    if (truncated_) return "truncated gzip stream: the file ends in the middle of the data";
    int code = Z_OK;
    const char* message = gzerror(file_, &code);
    return std::string("gzip read failed: ") + (message != nullptr ? message : "unknown error");
  }

 private:
  gzFile file_;
  bool truncated_ = false;
};

}  // namespace

Result<std::unique_ptr<LineSource>> OpenLineSource(const std::string& path,
                                                   std::size_t max_line_bytes) {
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
    return std::unique_ptr<LineSource>(std::make_unique<GzipLineSource>(path, max_line_bytes, gz));
  }
  return std::unique_ptr<LineSource>(
      std::make_unique<PlainFileLineSource>(path, max_line_bytes, fd, std::string(magic, got)));
}

}  // namespace amloc
