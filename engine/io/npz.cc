#include "engine/io/npz.h"

#include <zip.h>

namespace amloc {
namespace {

// Returns libzip's message for `archive`'s last error.
std::string ZipMessage(zip_t* archive) { return zip_error_strerror(zip_get_error(archive)); }

}  // namespace

Status WriteNpz(const std::string& path, const std::vector<NpzMember>& members) {
  int code = 0;
  zip_t* archive = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  if (archive == nullptr) {
    zip_error_t error;
    zip_error_init_with_code(&error, code);
    const std::string message = zip_error_strerror(&error);
    zip_error_fini(&error);
    return MakeError(path, 0, "", "cannot create the archive: " + message);
  }
  for (const NpzMember& member : members) {
    // The buffers outlive zip_close, which reads them; libzip does not free them.
    zip_source_t* source =
        zip_source_buffer(archive, member.bytes.data(), member.bytes.size(), /*freep=*/0);
    const zip_int64_t index =
        source == nullptr ? -1 : zip_file_add(archive, member.name.c_str(), source, 0);
    if (index < 0) {
      const std::string message = ZipMessage(archive);
      if (source != nullptr) zip_source_free(source);
      zip_discard(archive);
      return MakeError(path, 0, member.name, "cannot add to the archive: " + message);
    }
    zip_set_file_compression(archive, static_cast<zip_uint64_t>(index), ZIP_CM_DEFLATE, 0);
  }
  if (zip_close(archive) != 0) {
    const std::string message = ZipMessage(archive);
    zip_discard(archive);
    return MakeError(path, 0, "", "cannot write the archive: " + message);
  }
  return Status();
}

}  // namespace amloc
