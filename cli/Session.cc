#include "cli/Session.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <ostream>

#include "frontend/Reply.h"
#include "ir/InputFile.h"
#include "ir/Sarif.h"

namespace humanav::cli {

void addInputFlags(ArgParser& args) {
  args.option("--from", "DIALECT", "input dialect", "auto").choices({"auto", "dlv", "dlv2", "clingo", "core2"});
  args.flag("--reply", "treat every input as a raw LLM reply (markdown fences and prose)");
  args.flag("--no-reply", "never treat an input as an LLM reply");
  args.flag("--allow-scripts", "keep #script blocks instead of refusing them");
  args.repeated("--include-path", "DIR", "allow #include of files below DIR");
  args.repeated("--warn", "ID", "enable the diagnostic ID");
  args.repeated("--no-warn", "ID", "silence the warning or note ID");
  args.optionalValue("-Werror", "ID", "turn every warning (or only ID) into an error");
  args.option("--diagnostics-format", "FORMAT", "how diagnostics are written to standard error", "text")
      .choices({"text", "json", "sarif"});
  args.option("--max-diagnostics", "N",
              "show at most N errors and N warnings per file, and how many were left out (0: all; default: 20 "
              "errors, 50 warnings)");
  args.option("--max-input-size", "BYTES", "refuse an input file larger than BYTES (suffixes K, M, G)", "64M");
  args.option("--maxint", "N", "DLV's integer bound when the program has no '#maxint = N.' (DLV's -N=N)").alias("-N");
}

static bool checkIds(const std::vector<std::string>& ids, const ArgParser& args, std::ostream& err,
                     std::string_view flag) {
  for (const auto& id : ids) {
    if (!findDiagnostic(id)) {
      args.usageError(
          err, "unknown diagnostic id '" + id + "' in " + std::string(flag) + " (see docs/diagnostics/README.md)");
      return false;
    }
  }
  return true;
}

std::optional<InputOptions> readInputFlags(const ArgParser& args, std::ostream& err) {
  InputOptions options;
  std::optional<Dialect> dialect = parseDialect(args.value("--from"));
  if (!dialect) {
    args.usageError(err, "unknown dialect '" + args.value("--from") + "'");
    return std::nullopt;
  }
  options.parse.dialect = *dialect;
  options.parse.allow_scripts = args.has("--allow-scripts");
  options.parse.include_paths = args.values("--include-path");
  if (args.has("--reply") && args.has("--no-reply")) {
    args.usageError(err, "--reply and --no-reply exclude each other");
    return std::nullopt;
  }
  options.reply = args.has("--reply")      ? ReplyMode::Always
                  : args.has("--no-reply") ? ReplyMode::Never
                                           : ReplyMode::Detect;
  std::string format = args.value("--diagnostics-format");
  options.diagnostics_format = format == "json"    ? DiagnosticFormat::Json
                               : format == "sarif" ? DiagnosticFormat::Sarif
                                                   : DiagnosticFormat::Text;
  if (!parseByteSize(args.value("--max-input-size"), options.max_input_bytes)) {
    args.usageError(
        err, "--max-input-size needs a size in bytes such as 64M or 1G, got '" + args.value("--max-input-size") + "'");
    return std::nullopt;
  }
  setDefaultMaxInputBytes(options.max_input_bytes);  // also for the library's own reads (--kb, #include)
  options.diagnostics.enable = args.values("--warn");
  options.diagnostics.disable = args.values("--no-warn");
  for (const auto& id : args.values("-Werror")) {
    if (id.empty())
      options.diagnostics.all_warnings_as_errors = true;
    else
      options.diagnostics.as_error.push_back(id);
  }
  options.diagnostics.max_errors = kDefaultMaxErrorsShown;
  options.diagnostics.max_warnings = kDefaultMaxWarningsShown;
  if (args.has("--max-diagnostics")) {
    std::optional<std::uint64_t> n = parseCount(args.value("--max-diagnostics"));
    if (!n || *n > 1000000000u) {
      args.usageError(err, "--max-diagnostics takes a number of diagnostics per file (0: all), not '" +
                               args.value("--max-diagnostics") + "'");
      return std::nullopt;
    }
    options.diagnostics.max_errors = options.diagnostics.max_warnings = static_cast<std::size_t>(*n);
  }
  if (args.has("--maxint")) {
    std::optional<std::uint64_t> n = parseCount(args.value("--maxint"));
    if (!n || *n > 2147483647u) {
      args.usageError(err, "--maxint takes a number between 0 and 2147483647, not '" + args.value("--maxint") + "'");
      return std::nullopt;
    }
    options.maxint = static_cast<std::int64_t>(*n);
  }
  if (!checkIds(options.diagnostics.enable, args, err, "--warn") ||
      !checkIds(options.diagnostics.disable, args, err, "--no-warn") ||
      !checkIds(options.diagnostics.as_error, args, err, "-Werror"))
    return std::nullopt;
  return options;
}

bool hasMarkdownExtension(std::string_view path) {
  auto endsWith = [&](std::string_view suffix) {
    return path.size() >= suffix.size() && path.substr(path.size() - suffix.size()) == suffix;
  };
  return endsWith(".md") || endsWith(".markdown") || endsWith(".txt");
}

Session::Session(CommandContext& context, InputOptions options)
    : context_(context),
      options_(std::move(options)),
      sources_(std::make_unique<SourceManager>()),
      diagnostics_(std::make_unique<DiagnosticEngine>(*sources_, options_.diagnostics)) {
  if (options_.diagnostics_format == DiagnosticFormat::Json)
    useJsonOutput(context_.err);
  else if (options_.diagnostics_format == DiagnosticFormat::Sarif)
    useSarifOutput(context_.err);
  else
    useTextOutput(context_.err);
}

Session::~Session() = default;

void Session::useTextOutput(std::ostream& out) {
  // Replacing a consumer is only meaningful before anything was delivered.
  diagnostics_ = std::make_unique<DiagnosticEngine>(*sources_, options_.diagnostics);
  consumer_ = std::make_unique<TextDiagnosticConsumer>(out);
  diagnostics_->addConsumer(consumer_.get());
}

void Session::useJsonOutput(std::ostream& out) {
  diagnostics_ = std::make_unique<DiagnosticEngine>(*sources_, options_.diagnostics);
  consumer_ = std::make_unique<JsonDiagnosticConsumer>(out);
  diagnostics_->addConsumer(consumer_.get());
}

void Session::useSarifOutput(std::ostream& out) {
  diagnostics_ = std::make_unique<DiagnosticEngine>(*sources_, options_.diagnostics);
  SarifToolInfo tool;
  tool.version = HUMANAV_VERSION;
  std::error_code error;
  std::filesystem::path cwd = std::filesystem::current_path(error);
  if (!error) tool.working_directory = cwd.string();
  consumer_ = std::make_unique<SarifDiagnosticConsumer>(out, std::move(tool));
  diagnostics_->addConsumer(consumer_.get());
}

std::optional<FileId> Session::read(const std::string& path, Origin origin) {
  std::string name = path;
  ReadResult read;
  if (path == "-") {
    name = kStdinName;
    if (!claimStdin()) return std::nullopt;
    read = readInputStream(context_.in, name, options_.max_input_bytes);
  } else {
    read = readInputFile(path, "", options_.max_input_bytes);
  }
  if (!read.ok()) {
    diagnostics_->report(read.status == ReadStatus::TooLarge ? DiagId::LimitExceeded : DiagId::IoError, {},
                         read.message);
    return std::nullopt;
  }
  return sources_->addBuffer(std::move(name), std::move(read.text), origin);
}

bool Session::claimStdin() {
  if (stdin_used_) {
    diagnostics_->report(DiagId::IoError, {}, "standard input ('-') can be read only once");
    return false;
  }
  stdin_used_ = true;
  return true;
}

// Decides whether the buffer is an LLM reply and returns the buffer to parse.
static std::optional<ParsedFile> prepare(FileId file, ReplyMode mode, SourceManager& sources,
                                         DiagnosticEngine& diagnostics) {
  ParsedFile parsed;
  parsed.file = file;
  parsed.code = file;
  const Buffer& buffer = sources.buffer(file);
  switch (mode) {
    case ReplyMode::Always: parsed.was_reply = true; break;
    case ReplyMode::Never: parsed.was_reply = false; break;
    case ReplyMode::Detect:
      // Binary input is never a reply: the parser reports it as such.
      parsed.was_reply = buffer.text.find('\0') == std::string::npos &&
                         (hasMarkdownExtension(buffer.name) || frontend::looksLikeReply(buffer.text));
      break;
  }
  if (parsed.was_reply) {
    std::optional<FileId> code = frontend::extractReplyCode(file, sources, diagnostics);
    if (!code) return std::nullopt;  // [no-code-in-reply] was reported
    parsed.code = *code;
  }
  return parsed;
}

std::optional<ParsedFile> Session::parse(FileId file, std::optional<Dialect> dialect, ir::Program& into) {
  std::optional<ParsedFile> parsed = prepare(file, options_.reply, *sources_, *diagnostics_);
  if (!parsed) return std::nullopt;
  frontend::ParseOptions parse_options = options_.parse;
  if (dialect) parse_options.dialect = *dialect;
  ir::Program program = frontend::parseProgram(parsed->code, *sources_, *diagnostics_, parse_options, &parsed->summary);
  if (into.statements.empty() && into.dialect == Dialect::Auto) into.dialect = program.dialect;
  into.features.merge(program.features);
  // The comments after an earlier file's last statement stay before this file's first one; this
  // file's own last comments end the program (emit writes them; they were dropped before).
  if (!into.end_comments.empty() && !program.statements.empty()) {
    auto& first = program.statements.front().comments;
    first.insert(first.begin(), into.end_comments.begin(), into.end_comments.end());
    into.end_comments.clear();
  }
  into.end_comments.insert(into.end_comments.end(), program.end_comments.begin(), program.end_comments.end());
  for (auto& statement : program.statements) into.statements.push_back(std::move(statement));
  return parsed;
}

std::optional<ParsedFile> Session::parseStreaming(FileId file, std::optional<Dialect> dialect,
                                                  const frontend::StatementSink& sink) {
  std::optional<ParsedFile> parsed = prepare(file, options_.reply, *sources_, *diagnostics_);
  if (!parsed) return std::nullopt;
  frontend::ParseOptions parse_options = options_.parse;
  if (dialect) parse_options.dialect = *dialect;
  parsed->summary = frontend::parseBuffer(parsed->code, *sources_, *diagnostics_, parse_options, sink);
  return parsed;
}

LoadedProgram Session::load(const std::vector<std::string>& paths, Origin origin) {
  LoadedProgram loaded;
  for (const auto& path : paths) {
    std::optional<FileId> file = read(path, origin);
    if (!file) {
      loaded.io_failed = true;
      continue;
    }
    if (auto parsed = parse(*file, std::nullopt, loaded.program)) loaded.files.push_back(*parsed);
  }
  return loaded;
}

backend::EmitResult Session::emitForClingo(const ir::Program& program) {
  backend::EmitOptions options;
  options.target = Dialect::Clingo;
  options.keep_comments = false;  // the solver does not need them
  options.maxint = options_.maxint;
  return backend::emit(program, options, *diagnostics_);
}

void Session::flush() { diagnostics_->flush(); }

void Session::finish() {
  if (finished_) return;
  finished_ = true;
  diagnostics_->finish();
}

std::optional<int> Session::stopAfterLoad(const LoadedProgram& loaded) {
  if (!loaded.io_failed && !diagnostics().hasErrors()) return std::nullopt;
  finish();
  return loaded.io_failed ? kExitUsage : kExitErrors;
}

}  // namespace humanav::cli
