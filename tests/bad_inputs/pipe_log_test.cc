// Logs read from a pipe or FIFO (`--log <(zcat log.gz)`, a named pipe): the bytes
// read to sniff the format are kept (they were lost to a rewind that a pipe cannot
// do), lines arrive as soon as they are written, and a gzip pipe is refused with
// the reason.
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <string>
#include <thread>
#include <variant>

#include "engine/log/log_reader.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

// A FIFO in a fresh folder, removed at the end.
class Fifo {
 public:
  Fifo() : dir_("amloc_fifo"), path_(dir_.File("log.fifo")) {
    REQUIRE(::mkfifo(path_.c_str(), 0600) == 0);
  }
  // Returns the FIFO's path.
  const std::string& path() const { return path_; }

 private:
  test::TempDir dir_;
  std::string path_;
};

// Writes `bytes` into the FIFO from another thread (opening blocks until read).
std::thread Feed(const std::string& path, std::string bytes) {
  return std::thread([path, bytes] {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) return;
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  });
}

TEST_CASE("A log read from a FIFO keeps its first bytes", "[bad_inputs][log][pipe]") {
  Fifo fifo;
  std::thread writer = Feed(fifo.path(), "ODOM 1.5 2 3 0 0 0 7 h 7\nODOM 4 5 6 0 0 0 8 h 8");
  Result<std::unique_ptr<LogReader>> reader = LogReader::Open(fifo.path());
  REQUIRE(reader.ok());
  Result<std::optional<LogRecord>> first = reader.value()->Next();
  Result<std::optional<LogRecord>> second = reader.value()->Next();
  Result<std::optional<LogRecord>> end = reader.value()->Next();
  writer.join();
  // The first line used to come out as "OM 1.5 2 …", a skipped unknown message.
  REQUIRE(first.ok());
  REQUIRE(first.value());
  CHECK(std::get<OdometryRecord>(*first.value()).odom.x == 1.5);
  REQUIRE(second.ok());
  REQUIRE(second.value());
  CHECK(std::get<OdometryRecord>(*second.value()).timestamp == 8);
  REQUIRE(end.ok());
  CHECK_FALSE(end.value());
  CHECK(reader.value()->stats().skipped_by_type.empty());
}

TEST_CASE("A one-byte log from a FIFO is read whole", "[bad_inputs][log][pipe]") {
  Fifo fifo;
  std::thread writer = Feed(fifo.path(), "#");
  Result<std::unique_ptr<LineSource>> source = OpenLineSource(fifo.path());
  REQUIRE(source.ok());
  std::optional<std::string> line = source.value()->NextLine();
  writer.join();
  REQUIRE(line);
  CHECK(*line == "#");
  CHECK_FALSE(source.value()->NextLine());
}

TEST_CASE("A gzip log through a FIFO is refused with the reason", "[bad_inputs][log][pipe]") {
  Fifo fifo;
  std::thread writer = Feed(fifo.path(), std::string("\x1f\x8b\x08\x00", 4));
  Result<std::unique_ptr<LineSource>> source = OpenLineSource(fifo.path());
  writer.join();
  REQUIRE_FALSE(source.ok());
  CHECK(source.error().file == fifo.path());
  CHECK_THAT(source.error().message, Catch::Contains("regular file"));
}

}  // namespace
}  // namespace amloc
