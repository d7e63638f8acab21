// `humanav eval SUITE --responses DIR | --llm URL --model NAME...`: the paper's experiment (its
// Tables II-IV) as a command. For each instruction of the suite and each model (a subdirectory of
// DIR holding one recorded reply per instruction id, or a model asked through the repair loop,
// llm/ModelReplies.h), llm::evaluate assesses the reply as written and after humanav's repairs; the
// table (markdown, CSV or JSON) and a summary per model follow.
//
// This file reads the flags and the sources of replies; every row is assessed in a worker process
// (cli/EvalPool.h: a crash or a grounding that does not end takes only one row down), and
// cli/EvalReport.h writes the tables. With --llm, each worker asks the model itself: a row is a
// conversation of up to --rounds requests, each needing the solver's assessment of the previous
// reply, so --jobs rows' requests run at once, each worker with its own client (which honours 429's
// Retry-After and backs off on its own).
#ifdef HUMANAV_HAVE_PLANNER
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli/Args.h"
#include "cli/Command.h"
#include "cli/EvalHtml.h"
#include "cli/EvalPool.h"
#include "cli/EvalReport.h"
#include "cli/OutputFile.h"
#include "cli/ReportPage.h"
#include "cli/Supervisor.h"
#include "cli/TranslateLlm.h"
#include "ir/InputFile.h"
#include "llm/Eval.h"
#include "llm/Http.h"
#include "llm/ModelReplies.h"

namespace humanav::cli {
namespace {

using Json = nlohmann::ordered_json;

// --model NAME: a name the table and the request carry, and (sanitised) a directory name.
std::string modelNameProblem(const std::string& model) {
  if (model.empty()) return "--model needs a name, got ''";
  if (model.size() > 200) return "--model: a name of at most 200 bytes, got " + std::to_string(model.size());
  for (unsigned char c : model)
    if (c < 0x20 || c == 0x7F) return "--model: the name holds a control character";
  return "";
}

int runEval(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("eval",
                 "humanav eval SUITE --responses DIR [--format md|csv|json] [-o OUT] [--jobs N]\n"
                 "       humanav eval SUITE --llm URL --model NAME [--model NAME...] [--rounds N] [--transcript FILE]\n"
                 "                    [--save-responses DIR] [--format md|csv|json] [-o OUT] [--jobs N]\n"
                 "       humanav eval SUITE --replay FILE [--model NAME...] [--rounds N] [--save-responses DIR]",
                 "The paper's experiment (its Tables II-IV): for each instruction of SUITE and each model, is the\n"
                 "reply syntactically valid, does it mean the expected maneuvers (verify: the solver compares the\n"
                 "plans of the knowledge base and the constraints with the expected sequence), how many lines of\n"
                 "code; before and after humanav's repairs (fix --kb builtin), with the diagnostics found. A\n"
                 "summary per model follows.\n"
                 "SUITE: one instruction a line, '[id<TAB>]instruction<TAB>expected[<TAB>scenario]' (the format of\n"
                 "tests/data/instructions.tsv; a row without an id gets L<line>). DIR: DIR/<model>/<id>.md (or\n"
                 ".txt, .lp, .dl), one recorded reply per model and instruction; a missing reply is a row that\n"
                 "says so. Rounds are 0 for recorded replies.\n"
                 "With --llm URL --model NAME (repeatable: one model per --model) each model is asked every\n"
                 "instruction as translate --llm asks it (the same prompt, HUMANAV_LLM_API_KEY, timeouts, retries\n"
                 "and repair loop); the row is its last reply, Rounds the rounds it took. A request that fails is\n"
                 "a row 'llm-error' with the reason, and the other rows go on. --transcript FILE records every\n"
                 "request and reply (never the key); --replay FILE runs from it with no network;\n"
                 "--save-responses DIR writes each last reply as DIR/<model>/<id>.md, for --responses DIR.\n"
                 "Each reply is assessed in a worker process (--jobs at once; with --llm the workers also ask the\n"
                 "model); one that exceeds --time-limit or crashes is a row that says so. A progress bar is drawn\n"
                 "on standard error when it is a terminal.\n"
                 "Exit status: 0 the table was written (rows that failed say so in it), 2 usage or I/O error (an\n"
                 "unreadable or broken suite or transcript, DIR not a directory, OUT not writable).");
  args.option("--responses", "DIR", "the recorded replies: DIR/<model>/<instruction id>.md");
  args.option("--llm", "URL", "ask the models at this OpenAI-compatible base URL (https://.../v1) instead");
  args.repeated("--model", "NAME", "a model to ask (with --llm or --replay; once per model)");
  addLlmClientFlags(args, "write every request and reply to FILE (JSON lines, one session per row; never the key)",
                    "answer the requests from an eval transcript instead of the network");
  args.option("--save-responses", "DIR", "write each model's last reply as DIR/<model>/<id>.md (with --llm)");
  args.option("--format", "FORMAT", "md (the paper's tables), csv (one row per reply) or json", "md")
      .choices({"md", "csv", "json"});
  args.option("-o", "OUT", "write the table to OUT (default: standard output)").alias("--output");
  args.option("--report", "FILE.html",
              "also write the tables as one self-contained HTML page, each row's plans drawn on demand");
  args.option("--jobs", "N", "worker processes (default: the number of cores)").alias("-j");
  args.option("--from", "DIALECT", "the dialect the replies are read as (recorded replies)", "auto")
      .choices({"auto", "dlv", "dlv2", "clingo", "core2"});
  args.option("--to", "DIALECT",
              "the dialect the repairs write (default: the one each reply was read as; with --llm: the one asked "
              "for, dlv or clingo, default dlv)")
      .choices({"dlv", "dlv2", "clingo", "core2"});
  args.option("--max-reply-size", "BYTES", "a larger reply is a row 'too-large', not read (suffixes K, M, G)", "1M");
  addLimitFlags(args, "seconds per reply (not counting the wait for a model's reply)");
  args.positionals("SUITE", "the instructions and their expected sequences", 1);
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  if (args.positional().size() != 1) return args.usageError(context.err, "eval takes exactly one SUITE");
  const bool asks = args.has("--llm") || args.has("--replay");
  if (asks && args.has("--responses"))
    return args.usageError(context.err,
                           "--responses DIR and --llm URL (or --replay FILE) are two sources of replies; give one");
  if (!asks) {
    for (const char* flag : {"--model", "--rounds", "--transcript", "--save-responses", "--connect-timeout",
                             "--request-timeout", "--llm-allow-plaintext-key"})
      if (args.has(flag))
        return args.usageError(context.err, std::string(flag) + " needs --llm URL (or --replay FILE)");
    if (!args.has("--responses"))
      return args.usageError(context.err,
                             "give the replies: --responses DIR (recorded) or --llm URL --model NAME (asked)");
  }
  std::vector<std::string> model_flags = args.values("--model");
  if (args.has("--llm") && model_flags.empty())
    return args.usageError(context.err, "--llm needs --model NAME (the model to ask; once per model)");
  for (std::size_t i = 0; i < model_flags.size(); ++i) {
    if (std::string problem = modelNameProblem(model_flags[i]); !problem.empty())
      return args.usageError(context.err, problem);
    if (std::find(model_flags.begin(), model_flags.begin() + static_cast<long>(i), model_flags[i]) !=
        model_flags.begin() + static_cast<long>(i))
      return args.usageError(context.err, "--model '" + model_flags[i] + "' is given twice");
  }
  if (asks && args.has("--from"))
    return args.usageError(context.err,
                           "--from does not apply to --llm: the dialect of a reply is inferred, and --to says which "
                           "one is asked for");
  if (asks && args.has("--to") && args.value("--to") != "dlv" && args.value("--to") != "clingo")
    return args.usageError(context.err, "--to with --llm is dlv or clingo (the dialects the prompt asks for)");
  std::optional<LlmClientFlags> client_flags;
  if (asks) {
    client_flags = readLlmClientFlags(args, context.err);
    if (!client_flags) return kExitUsage;
  }
  auto limits = readLimitFlags(args, context.err);
  if (!limits) return kExitUsage;
  std::size_t jobs = std::max<long>(1, ::sysconf(_SC_NPROCESSORS_ONLN));
  if (args.has("--jobs")) {
    auto n = parseCount(args.value("--jobs"));
    if (!n || *n < 1 || *n > 256)
      return args.usageError(context.err,
                             "--jobs needs a number of processes from 1 to 256, got '" + args.value("--jobs") + "'");
    jobs = static_cast<std::size_t>(*n);
  }
  std::size_t max_reply = 0;
  if (!parseByteSize(args.value("--max-reply-size"), max_reply))
    return args.usageError(context.err,
                           "--max-reply-size needs a size such as 1M, got '" + args.value("--max-reply-size") + "'");
  llm::AssessOptions options;
  options.dialect = *parseDialect(args.value("--from"));
  if (args.has("--to")) options.target = parseDialect(args.value("--to"));
  options.max_reply_bytes = max_reply;

  const std::string suite_path = args.positional().front();
  auto fail = [&](const std::string& message, const char* id = "io-error") {
    context.err << "humanav eval: error: " << message << " [" << id << "]\n";
    return kExitUsage;
  };
  if (args.has("--llm"))
    if (std::string why = llm::checkBaseUrl(args.value("--llm")); !why.empty())
      return fail("--llm '" + llm::redactUrl(args.value("--llm")) + "' is not usable: " + why, "llm-bad-url");
  if (std::string why = plaintextKeyRefusal(args); !why.empty())
    return fail("--llm '" + llm::redactUrl(args.value("--llm")) + "' is refused: " + why +
                    "; nothing was sent (use https://, a server on this machine, or --llm-allow-plaintext-key)",
                "llm-plaintext-key");
  ReadResult read = suite_path == "-" ? readInputStream(context.in, "<stdin>") : readInputFile(suite_path, "the suite");
  if (!read.ok()) return fail(read.message);
  llm::Suite suite = llm::parseSuite(read.text);
  if (!suite.errors.empty()) {
    for (const auto& e : suite.errors)
      context.err << suite_path << (e.line ? ":" + std::to_string(e.line) : std::string()) << ": error: " << e.message
                  << "\n";
    if (suite.errors.size() == 1 && suite.errors.front().line == 0)  // empty, or binary: no line is to blame
      context.err << "humanav eval: nothing was evaluated\n";
    else
      context.err << "humanav eval: the suite has " << suite.errors.size() << " broken line"
                  << (suite.errors.size() == 1 ? "" : "s") << "; nothing was evaluated\n";
    return kExitUsage;
  }
  std::string error;
  std::optional<llm::RecordedReplies> recorded;
  std::optional<llm::ModelReplies> asked;
  ReplyOrigin origin;
  if (!asks) {
    const std::string dir = args.value("--responses");
    recorded = llm::RecordedReplies::open(dir, max_reply, &error);
    if (!recorded) return fail("--responses: " + error);
    if (recorded->models().empty())
      return fail("--responses: '" + dir + "' holds no model directory (DIR/<model>/<id>.md)");
    origin.where = dir;
  } else {
    llm::ModelRepliesOptions ask;
    if (args.has("--llm")) ask.client.base_url = args.value("--llm");
    ask.client.connect_timeout_seconds = client_flags->connect_timeout_seconds;
    ask.client.request_timeout_seconds = client_flags->request_timeout_seconds;
    ask.client.allow_plaintext_key = client_flags->allow_plaintext_key;
    ask.rounds = client_flags->rounds;
    ask.target = args.value("--to") == "clingo" ? Dialect::Clingo : Dialect::Dlv;
    ask.keep_transcript = args.has("--transcript");
    ask.version = HUMANAV_VERSION;
    ask.on_network = reportModelWait;
    origin.rounds = ask.rounds;
    origin.dialect = llm::targetName(ask.target);
    origin.transcript = args.has("--transcript") ? args.value("--transcript") : "";
    if (args.has("--replay")) {
      const std::string path = args.value("--replay");
      ReadResult transcript = readInputFile(path, "the transcript");
      if (!transcript.ok()) return fail(transcript.message);
      ask.api_key = llm::apiKeyFromEnvironment().value_or("");  // not sent: redacted from what a body echoes
      asked = llm::ModelReplies::replay(path, std::move(transcript.text), model_flags, std::move(ask), &error);
      if (!asked) {
        context.err << error << "\nhumanav eval: the transcript '" << path << "' cannot be replayed\n";
        return kExitUsage;
      }
      if (asked->models().empty()) return fail("--replay: '" + path + "' records no row");
      for (const auto& model : asked->models())  // the transcript's names, when no --model chose them
        if (std::string problem = modelNameProblem(model); !problem.empty())
          return fail("--replay: '" + path + "' records a model that cannot be one: " + problem);
      origin.kind = "replay";
      origin.where = path;
    } else {
      auto key = llm::apiKeyFromEnvironment();
      if (!key) return args.usageError(context.err, apiKeyRefused());
      ask.api_key = std::move(*key);
      asked.emplace(model_flags, std::move(ask));
      origin.kind = "llm";
      origin.where = llm::redactUrl(args.value("--llm"));
    }
  }
  const llm::ReplySource& source = recorded ? static_cast<const llm::ReplySource&>(*recorded) : *asked;
  std::vector<std::string> models = source.models();
  // Before anything is asked or written: -o and --transcript replace neither the suite, a reply, the
  // replayed transcript nor each other.
  if (auto clobbers = clobberProblem(args, {"-o", "--transcript", "--report"}, {"--responses", "--replay"}, true))
    return fail(*clobbers);

  // --save-responses DIR: one directory per model, named so that it never leaves DIR.
  namespace fs = std::filesystem;
  std::map<std::string, fs::path> save_dirs;
  if (args.has("--save-responses")) {
    const fs::path dir = args.value("--save-responses");
    std::map<std::string, std::string> taken;  // directory name -> model
    for (const auto& model : models) {
      std::string name = llm::modelDirectoryName(model);
      if (name.empty()) return fail("--save-responses: the model name '" + model + "' cannot name a directory");
      if (auto other = taken.find(name); other != taken.end())
        return fail("--save-responses: the models '" + other->second + "' and '" + model +
                    "' would share the directory '" + name + "'");
      taken[name] = model;
      save_dirs[model] = dir / name;
    }
    for (const auto& [model, path] : save_dirs) {  // only once every name is known to be usable
      std::error_code ec;
      if (fs::is_symlink(dir, ec) || fs::is_symlink(path, ec))
        return fail("--save-responses: '" + (fs::is_symlink(dir, ec) ? dir : path).string() +
                    "' is a symbolic link; the replies are written only into real directories below DIR");
      fs::create_directories(path, ec);
      if (ec || !fs::is_directory(path))
        return fail("--save-responses: cannot create '" + path.string() + "'" +
                    (ec ? ": " + ec.message() : std::string()));
    }
  }
  std::ofstream transcript_file;
  if (args.has("--transcript")) {
    transcript_file.open(args.value("--transcript"), std::ios::binary | std::ios::trunc);
    if (!transcript_file) return fail("cannot write the transcript '" + args.value("--transcript") + "'");
  }

  std::vector<EvalTask> tasks;
  for (const auto& entry : suite.entries)
    for (const auto& model : models) tasks.push_back({&entry, model});
  std::vector<std::string> save_errors;
  EvalRowSink sink = [&](std::size_t index, const Json& line) {
    if (transcript_file.is_open() && line.contains("transcript") && line["transcript"].is_string()) {
      transcript_file << line["transcript"].get<std::string>();
      transcript_file.flush();
    }
    const EvalTask& task = tasks[index];
    auto dir = save_dirs.find(task.model);
    if (dir != save_dirs.end() && line.contains("reply") && line["reply"].is_string() &&
        line["row"]["status"] == "assessed") {
      // A symlink already in the model's directory is replaced, not written through: replies never
      // leave DIR.
      const fs::path reply_path = dir->second / (task.entry->id + ".md");
      std::error_code ec;
      if (fs::is_symlink(reply_path, ec)) fs::remove(reply_path, ec);
      if (auto failed = writeFileAtomically(reply_path.string(), line["reply"].get<std::string>()))
        save_errors.push_back(*failed);
    }
  };
  bool terminal = &context.err == &std::cerr && ::isatty(STDERR_FILENO);
  EvalProgress progress(context.err, terminal, tasks.size());
  std::vector<Json> rows;
  if (origin.kind == "llm") llm::initNetwork();  // before any fork, while this process has one thread
  if (args.has("--no-isolation") || std::getenv("HUMANAV_NO_ISOLATION")) {
    rows = runEvalInProcess(tasks, source, options, progress, sink);
  } else {
    auto pooled = runEvalPool(tasks, source, options, *limits, jobs, progress, sink, &error);
    if (!pooled) return fail(error);
    rows = std::move(*pooled);
  }
  std::string format = args.value("--format");
  std::string text = format == "csv"    ? renderEvalCsv(rows)
                     : format == "json" ? renderEvalJson(suite, rows, models, suite_path, origin)
                                        : renderEvalMarkdown(suite, rows, suite_path, origin);
  if (args.has("--report")) {
    Json document =
        format == "json" ? Json::parse(text) : Json::parse(renderEvalJson(suite, rows, models, suite_path, origin));
    if (auto failed = writeFileAtomically(args.value("--report"), renderEvalHtml(document, commandLine("eval", argv))))
      return fail("cannot write the report '" + args.value("--report") + "': " + *failed);
  }
  if (args.has("-o") && args.value("-o") != "-") {
    if (auto failed = writeFileAtomically(args.value("-o"), text)) return fail(*failed);
  } else {
    context.out << text;
  }
  std::size_t llm_errors = static_cast<std::size_t>(
      std::count_if(rows.begin(), rows.end(), [](const Json& row) { return row["status"] == "llm-error"; }));
  if (llm_errors > 0)
    context.err << "humanav eval: " << llm_errors << " of " << rows.size() << " row" << (rows.size() == 1 ? "" : "s")
                << " got no reply from the model (status llm-error; the table says why)\n";
  if (transcript_file.is_open() && !transcript_file)
    return fail("the transcript '" + args.value("--transcript") + "' could not be written");
  if (!save_errors.empty()) return fail("--save-responses: " + save_errors.front());
  return kExitOk;
}

const bool registered = registerCommand(
    {"eval", "the paper's experiment: assess LLM replies (recorded or asked) against a suite", runEval});

}  // namespace
}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
