// The repair engine behind `humanav fix` (and the LLM repair loop): the repairs that keep the
// meaning, applied to a program or an LLM reply, in four steps.
//
//  1. Text repairs on the source buffer (they need re-parsing): the fix-its of the syntactic
//     diagnostics (missing '.', Prolog's is/\=/\+/=<, gringo 3 syntax, constructs of another
//     dialect; with a knowledge base also undefined-predicate's rename to the one KB predicate that
//     fits). Applied, re-parsed, repeated until nothing changes (at most kMaxTextRounds).
//  2. IR repairs: duplicate statements removed (always equal); with a knowledge base, unused rules
//     and subsumed constraints removed only when the solver proves, under the KB and every
//     scenario, that the answer sets stay the same.
//  3. The program is emitted in the target dialect (else the dialect it was read as): that is the
//     dialect rewrite, and it cuts the code out of an LLM reply (prose and fences go).
//  4. checkRepaired(): the result is parsed and checked again; the diagnostics left go to the
//     engine.
//
//   passes::RepairOptions options;            // parse options, target, knowledge, KB problems
//   passes::RepairResult r = passes::repair(file, sources, diagnostics, options);
//   FileId out = sources.addBuffer("<repaired>", r.text, Origin::User);
//   std::size_t errors_left = passes::checkRepaired(r, out, sources, diagnostics, options);
//
// Never prints, never exits; not thread-safe across calls that share a SourceManager or engine.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "frontend/Parser.h"
#include "ir/Diagnostic.h"
#include "passes/KbSetup.h"
#include "passes/Knowledge.h"

namespace humanav::passes {

inline constexpr int kMaxTextRounds = 8;

// One change the engine made, where it made it and the diagnostic id it answers.
struct RepairChange {
  std::string file;
  std::uint32_t line = 0, column = 0;  // 0: the whole file (e.g. the reply's code cut out)
  std::string id;                      // the diagnostic id the change answers (may be empty)
  std::string what;                    // "inserted '.'", "replaced 'is' with '='", ...
};
// "file:line:col: fixed: WHAT [id]" and {"file", "line", "column", "id", "change"} (nulls when absent).
std::string repairChangeText(const RepairChange& change);
nlohmann::ordered_json repairChangeJson(const RepairChange& change);

enum class ReplyDetection : std::uint8_t { Detect, Always, Never };

struct RepairOptions {
  frontend::ParseOptions parse;  // dialect (--from), scripts, include paths
  // Detect: a buffer without NUL bytes is an LLM reply when its name ends in .md/.markdown/.txt or
  // it holds a markdown fence (frontend::looksLikeReply).
  ReplyDetection reply = ReplyDetection::Detect;
  std::optional<Dialect> target;  // the dialect to write; default: the one the input was read as
  // With a knowledge base: renames to KB predicates, the static checks' KB knowledge, and the
  // solver-proven removals. Null: text repairs, duplicates and the dialect rewrite only.
  const Knowledge* knowledge = nullptr;
  // With `knowledge`: the KB problems' request (KB, traffic, scenarios) at a horizon; it reports its
  // own errors (an unreadable scenario) and returns nullopt for them. Called once for step 2 and once
  // for checkRepaired(). Null: the built-in handbook, right-hand traffic, no scenario.
  std::function<std::optional<KbRequest>(int horizon)> kb_request;
  int horizon = 0;                                        // 0: horizonOf(the program)
  const DiagnosticOptions* diagnostic_options = nullptr;  // for checkRepaired (--warn, -Werror, ...)
};

struct RepairResult {
  enum class Failure : std::uint8_t {
    None,
    NoCode,     // an LLM reply without code ([no-code-in-reply] was reported); nothing repaired
    KbRequest,  // kb_request failed (its errors were reported); `changes` holds what was done so far
  };
  Failure failure = Failure::None;
  bool was_reply = false;
  bool parse_ok = false;            // the last round parsed (else `text` is the last round's text as written)
  FileId code = kInvalidFile;       // the buffer the last round parsed
  Dialect dialect = Dialect::Auto;  // what the program was read as
  Dialect target = Dialect::Auto;   // what `text` is written in
  std::string text;                 // the repaired program
  std::vector<RepairChange> changes;
};

// Steps 1-3 on `file` (a buffer of `sources`). Diagnostics of the intermediate rounds stay private;
// the reply extraction's and the KB loading's go to `diagnostics`.
RepairResult repair(FileId file, SourceManager& sources, DiagnosticEngine& diagnostics, const RepairOptions& options);

// Step 4: parses `repaired` (the result's text, added as a buffer by the caller under the name it is
// written to) in the result's target dialect and runs every check on it (with the KB when
// options.knowledge). Returns the number of errors added to `diagnostics`.
std::size_t checkRepaired(const RepairResult& result, FileId repaired, SourceManager& sources,
                          DiagnosticEngine& diagnostics, const RepairOptions& options);

}  // namespace humanav::passes
