// Writing an output file so that it is either the new content or the old one, never half of
// either: the text goes to a temporary file in OUT's directory, is fsync'd and renamed over OUT
// (a symlink OUT is written through: its target is replaced). On failure (full disk, no
// permission) OUT keeps its old content and the temporary file is removed. An OUT that is one of
// the inputs (the same inode: the same path, a symlink or a hard link) is refused before anything
// is written. `-` is standard output; a device or FIFO (/dev/null) is written into as it is.
#pragma once

#include <absl/types/span.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "cli/Args.h"

namespace humanav::cli {

// The check every command that writes files makes before it does anything: no output (each value
// of the flags in `outputs`; '-' and devices aside) is a file the command reads (each value of the
// flags in `inputs`, and the positionals when `positionals_are_files`), none lies inside an input
// directory (eval --responses DIR), and no two outputs are the same file (-o and --transcript).
// A file is the same through a symlink or a hard link, and for outputs not yet written by path.
// The message for [io-error]/usage, or nullopt.
std::optional<std::string> clobberProblem(const ArgParser& args, std::initializer_list<std::string_view> outputs,
                                          std::initializer_list<std::string_view> inputs, bool positionals_are_files);

// Writes `text` to `path` atomically; an error message on failure (OUT unchanged).
std::optional<std::string> writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace humanav::cli
