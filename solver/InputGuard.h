// Finds `#include` and `#script` directives in clingo text exactly where clingo 5.4.1's lexer would
// see them, so that untrusted text can be refused before clingo reads any file or runs any code.
// A regular expression is not enough: a string literal or a comment can hold the same characters.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "backend/Emitter.h"
#include "ir/Diagnostic.h"

namespace humanav::solver {

enum class DirectiveKind : std::uint8_t { Include, Script };

struct DirectiveHit {
  DirectiveKind kind = DirectiveKind::Include;
  std::uint32_t offset = 0;  // byte offset of the '#'
  std::uint32_t length = 0;  // bytes of the directive keyword (or the whole `#script (python)` head)
  std::uint32_t line = 1;    // 1-based
  std::uint32_t column = 1;  // 1-based byte column
};

// Every `#include` and `#script` token of `text`, in order. The scan mirrors the states of clingo
// 5.4.1's lexer (libgringo/src/input/nongroundlexer.xch): strings with their three escapes, `%` and
// `#!` line comments, nested `%* *%` block comments (with `%` line comments inside them), and
// script bodies up to `#end` (whose content is not clingo code). Where the two could disagree the
// scan errs towards reporting a directive, never towards missing one.
std::vector<DirectiveHit> findDirectives(std::string_view text);

// Refuses `#include` always and `#script` unless `allow_scripts`, and a NUL byte (clingo would stop
// reading there), before clingo sees `text`; each refusal is reported at its place through `map`.
// Returns true when the text may go to clingo.
bool refuseUnsafeDirectives(const std::string& text, const backend::SourceMap* map, bool allow_scripts,
                            DiagnosticEngine& diagnostics);

}  // namespace humanav::solver
