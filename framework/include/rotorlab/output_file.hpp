// rotorlab/output_file.hpp — how the kernel and plugins write output files (docs/output.md).
//
// An output file is never seen half-written or written through a link: the content goes to a
// temporary file beside it (created with O_EXCL | O_NOFOLLOW), every write and the close are
// checked, and the temporary is renamed into place (rename replaces a link at the path itself,
// not its target). A failure throws rotorlab::Error naming the file and the system's reason
// (strerror(errno), e.g. "No space left on device") and removes the temporary, so a full disk
// never leaves an empty or truncated file under the final name.
#pragma once
#include <rotorlab/export.hpp>

#include <string>

namespace rotorlab {

/// Writes `content` to `path` atomically as described above; throws Error on any failure.
ROTORLAB_API void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace rotorlab
