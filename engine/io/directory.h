// Output folders and files: made on demand or checked before the work, with
// errors that name the path and the option it came from.
#ifndef AMLOC_ENGINE_IO_DIRECTORY_H_
#define AMLOC_ENGINE_IO_DIRECTORY_H_

#include <initializer_list>
#include <string>

#include "engine/common/status.h"

namespace amloc {

// Creates the folder `dir` and any missing parents unless it exists; an error
// names `dir` and the option `field` it came from (e.g. "out_dir"), also for an
// empty `dir`.
Status EnsureDirectory(const std::string& dir, const std::string& field);

// Checks, before any work, that the file `path` can be written: its folder exists
// and is writable and `path` is not a folder. An empty `path` (not asked for) is
// fine; an error names `path` and the option `field`.
Status CheckWritable(const std::string& path, const std::string& field);

// An output file and the option field it came from.
struct OutputPath {
  const std::string& path;
  const char* field;
};

// Returns the first CheckWritable error among `outputs`, ok when all can be written.
Status CheckAllWritable(std::initializer_list<OutputPath> outputs);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_DIRECTORY_H_
