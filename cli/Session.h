// What every subcommand that reads ASP input shares: the input flags, reading files (and `-`),
// recognising and extracting LLM replies, parsing, emitting for clingo and reporting diagnostics.
//
// clang-format off
//   ArgParser args("plan", "humanav plan --constraints FILE [options]", "...");
//   addInputFlags(args);         // --from, --reply, --allow-scripts, --include-path, -W...
//   if (auto status = args.parse(argv, context.err); status != ArgStatus::Ok)
//     return args.exitCode(status, context.out);
//   auto input = readInputFlags(args, context.err);
//   if (!input) return kExitUsage;
//   Session session(context, *input);   // diagnostics go to context.err as text
//   LoadedProgram loaded = session.load({args.value("--constraints")});
//   if (auto code = session.stopAfterLoad(loaded)) return *code;
//   ...
//   session.finish();                   // prints the diagnostics, sorted
//   return session.diagnostics().hasErrors() ? kExitErrors : kExitOk;
// clang-format on
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backend/Emitter.h"
#include "cli/Args.h"
#include "cli/Command.h"
#include "frontend/Parser.h"
#include "ir/Diagnostic.h"
#include "ir/Ir.h"

namespace humanav::cli {

enum class ReplyMode : std::uint8_t { Detect, Always, Never };
enum class DiagnosticFormat : std::uint8_t { Text, Json, Sarif };

struct InputOptions {
  frontend::ParseOptions parse;                                  // --from, --allow-scripts, --include-path
  DiagnosticOptions diagnostics;                                 // --warn, --no-warn, -Werror[=ID]
  ReplyMode reply = ReplyMode::Detect;                           // --reply / --no-reply
  DiagnosticFormat diagnostics_format = DiagnosticFormat::Text;  // --diagnostics-format (emit, solve, ...)
  std::size_t max_input_bytes = std::size_t{64} << 20;           // --max-input-size, per input file
  std::optional<std::int64_t> maxint;                            // --maxint N (DLV's -N=N)
};

// Declares --from, --reply, --no-reply, --allow-scripts, --include-path, --warn, --no-warn, -Werror
// and --diagnostics-format (how diagnostics are written to standard error).
void addInputFlags(ArgParser& args);
// Reads them back. Writes a usage error to `err` and returns nullopt for an unknown dialect or
// diagnostic id.
std::optional<InputOptions> readInputFlags(const ArgParser& args, std::ostream& err);

// One parsed input file (or the code extracted from it when it is an LLM reply).
struct ParsedFile {
  FileId file = kInvalidFile;  // the buffer as read
  FileId code = kInvalidFile;  // what was parsed: `file`, or the code extracted from the reply
  bool was_reply = false;
  frontend::ParseSummary summary;
};

struct LoadedProgram {
  ir::Program program;  // the statements of every file, in order
  std::vector<ParsedFile> files;
  bool io_failed = false;  // a file could not be read: exit code 2
};

// The name stdin is reported under.
inline constexpr const char* kStdinName = "<stdin>";

class Session {
 public:
  // Diagnostics are written to `context.err` (as --diagnostics-format says) unless redirected with
  // useTextOutput / useJsonOutput.
  Session(CommandContext& context, InputOptions options);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  void useTextOutput(std::ostream& out);
  void useJsonOutput(std::ostream& out);
  void useSarifOutput(std::ostream& out);  // SARIF 2.1.0 (ir/Sarif.h), written on finish()

  SourceManager& sources() { return *sources_; }
  DiagnosticEngine& diagnostics() { return *diagnostics_; }
  const InputOptions& options() const { return options_; }
  CommandContext& context() { return context_; }

  // Reads PATH ('-' = standard input, read once) into a new buffer. On failure reports [io-error]
  // and returns nullopt.
  std::optional<FileId> read(const std::string& path, Origin origin = Origin::User);
  // Marks standard input as used (for a command that reads it line by line itself); false with
  // [io-error] when an earlier '-' read it.
  bool claimStdin();
  // Parses one buffer, extracting the code first when it is an LLM reply (by --reply, a `.md` name
  // or frontend::looksLikeReply). `dialect` overrides --from when given.
  std::optional<ParsedFile> parse(FileId file, std::optional<Dialect> dialect, ir::Program& into);
  // The same, handing each statement to `sink` instead of keeping it (for huge inputs).
  std::optional<ParsedFile> parseStreaming(FileId file, std::optional<Dialect> dialect,
                                           const frontend::StatementSink& sink);
  // Reads and parses every path into one program.
  LoadedProgram load(const std::vector<std::string>& paths, Origin origin = Origin::User);

  // Emits `program` for clingo (what the embedded solver reads).
  backend::EmitResult emitForClingo(const ir::Program& program);

  // Delivers the diagnostics so far (sorted) without ending the output (text only).
  void flush();
  // Delivers everything and closes the output (the JSON document). Call once, at the end.
  void finish();
  // After load(): when the files could not be read (exit 2) or hold errors (exit 1), finishes the
  // output and returns that exit code; otherwise nothing, and the command goes on.
  std::optional<int> stopAfterLoad(const LoadedProgram& loaded);

 private:
  CommandContext& context_;
  InputOptions options_;
  std::unique_ptr<SourceManager> sources_;
  std::unique_ptr<DiagnosticEngine> diagnostics_;
  std::unique_ptr<DiagnosticConsumer> consumer_;
  bool stdin_used_ = false;
  bool finished_ = false;
};

// True when a file name says "markdown" (a saved chat reply).
bool hasMarkdownExtension(std::string_view path);

}  // namespace humanav::cli
