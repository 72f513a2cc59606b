// Output folders: made on demand, with an error that names the folder.
#ifndef AMLOC_ENGINE_IO_DIRECTORY_H_
#define AMLOC_ENGINE_IO_DIRECTORY_H_

#include <string>

#include "engine/common/status.h"

namespace amloc {

// Creates the folder `dir` unless it exists (its parent must); an error names
// `dir` and the option `field` it came from (e.g. "out_dir"), also for an empty `dir`.
Status EnsureDirectory(const std::string& dir, const std::string& field);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_DIRECTORY_H_
