#pragma once
// Atomic file output: write to a temporary file in the target's directory, rename on success,
// so a failed write never leaves a half-written file under the requested name.
#include <filesystem>
#include <functional>
#include <ostream>

namespace quadra::mesh::io {

/// Opens a temporary file next to path, calls write(stream), flushes, closes and renames it to
/// path. If write throws or the stream fails, the temporary file is removed and an exception
/// propagates (write's own, or geometry::InputError "cannot write <path>: <reason>"); an
/// existing file at path is then left untouched.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace quadra::mesh::io
