// LLM replies: raw model output with markdown fences and prose, reduced to the ASP code in it.
#pragma once

#include <optional>

#include "ir/Diagnostic.h"

namespace humanav::frontend {

// True when the text holds a markdown fence (outside #script and block comments): then it is an LLM
// reply. Prose alone does not make one (a program file with a sentence in it is a syntax error
// there); files named *.md, *.markdown or *.txt are replies by their name (the callers check it).
bool looksLikeReply(std::string_view text);

// Cuts the code blocks out of the reply in `reply` into a new extracted buffer whose segments map
// every offset back to the reply, so diagnostics point at the reply's own line:column. Reports
// [no-code-in-reply] and returns nullopt when there is no code at all.
std::optional<FileId> extractReplyCode(FileId reply, SourceManager& sources, DiagnosticEngine& diagnostics);

}  // namespace humanav::frontend
