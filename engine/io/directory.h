// Output folders.
#ifndef AMLOC_ENGINE_IO_DIRECTORY_H_
#define AMLOC_ENGINE_IO_DIRECTORY_H_

#include <string>

#include "engine/common/status.h"

namespace amloc {

// Creates the folder `dir` (its parent must exist); one that exists already is
// fine. An error names `field`, the option that gave the folder.
Status MakeDirectory(const std::string& dir, const std::string& field);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_DIRECTORY_H_
