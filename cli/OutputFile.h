// Writing an output file so that it is either the new content or the old one, never half of
// either: the text goes to a temporary file in OUT's directory, is fsync'd and renamed over OUT
// (a symlink OUT is written through: its target is replaced). On failure (full disk, no
// permission) OUT keeps its old content and the temporary file is removed. An OUT that is one of
// the inputs (the same inode: the same path, a symlink or a hard link) is refused before anything
// is written. `-` is standard output; a device or FIFO (/dev/null) is written into as it is.
#pragma once

#include <absl/types/span.h>

#include <optional>
#include <string>

namespace humanav::cli {

// An error message (for [io-error]) when OUT is one of `inputs` ('-' entries are skipped); a
// vector of paths or a braced list ({path}).
std::optional<std::string> outputIsInput(const std::string& out, absl::Span<const std::string> inputs);

// Writes `text` to `path` atomically; an error message on failure (OUT unchanged).
std::optional<std::string> writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace humanav::cli
