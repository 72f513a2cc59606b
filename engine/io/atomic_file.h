// Atomic file output: everything is written to `path.tmp` and renamed over `path`
// only once complete, so a reader never sees a half-written file.
#ifndef AMLOC_ENGINE_IO_ATOMIC_FILE_H_
#define AMLOC_ENGINE_IO_ATOMIC_FILE_H_

#include <cstdio>
#include <functional>
#include <string>

#include "engine/common/status.h"

namespace amloc {

// Opens `path`.tmp, lets `write` fill it, then renames it to `path`. Returns the
// first error (from `write`, a short write, close or rename); on error the
// temporary file is removed and `path` is left untouched.
Status WriteFileAtomically(const std::string& path, const std::function<Status(std::FILE*)>& write);

// Writes `contents` to `path` atomically (as WriteFileAtomically).
Status WriteTextFileAtomically(const std::string& path, const std::string& contents);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_ATOMIC_FILE_H_
