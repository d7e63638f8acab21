// `humanav eval SUITE --responses DIR`: the paper's experiment (its Tables II-IV) as a command. For
// each instruction of the suite and each model (a subdirectory of DIR holding one recorded reply per
// instruction id), llm::evaluate assesses the reply as written and after humanav's repairs; the
// table (markdown, CSV or JSON) and a summary per model follow.
//
// Every assessment runs in a worker process (cli/EvalPool.h: a worker that exceeds --time-limit on
// one reply is killed, one that dies is a "crashed" row, the other rows go on); the tables are
// written by cli/EvalReport.h. This file holds the command: its flags, the suite and the replies.
#ifdef HUMANAV_HAVE_PLANNER
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "cli/Args.h"
#include "cli/Command.h"
#include "cli/EvalPool.h"
#include "cli/EvalReport.h"
#include "cli/OutputFile.h"
#include "cli/Supervisor.h"
#include "ir/InputFile.h"
#include "llm/Eval.h"

namespace humanav::cli {
namespace {

using Json = nlohmann::ordered_json;

int runEval(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("eval", "humanav eval SUITE --responses DIR [--format md|csv|json] [-o OUT] [--jobs N]",
                 "The paper's experiment (its Tables II-IV): for each instruction of SUITE and each model, is the\n"
                 "reply syntactically valid, does it mean the expected maneuvers (verify: the solver compares the\n"
                 "plans of the knowledge base and the constraints with the expected sequence), how many lines of\n"
                 "code; before and after humanav's repairs (fix --kb builtin), with the diagnostics found. A\n"
                 "summary per model follows.\n"
                 "SUITE: one instruction a line, '[id<TAB>]instruction<TAB>expected[<TAB>scenario]' (the format of\n"
                 "tests/data/instructions.tsv; a row without an id gets L<line>). DIR: DIR/<model>/<id>.md (or\n"
                 ".txt, .lp, .dl), one recorded reply per model and instruction; a missing reply is a row that\n"
                 "says so. Replies come only from --responses: asking a model (--llm URL --model NAME) is not\n"
                 "implemented for eval yet. Rounds are 0 for recorded replies.\n"
                 "Each reply is assessed in a worker process (--jobs at once); one that exceeds --time-limit or\n"
                 "crashes is a row that says so. A progress bar is drawn on standard error when it is a terminal.\n"
                 "Exit status: 0 the table was written, 2 usage or I/O error (an unreadable or broken suite, DIR not\n"
                 "a directory, OUT not writable).");
  args.option("--responses", "DIR", "the recorded replies: DIR/<model>/<instruction id>.md");
  args.option("--format", "FORMAT", "md (the paper's tables), csv (one row per reply) or json", "md")
      .choices({"md", "csv", "json"});
  args.option("-o", "OUT", "write the table to OUT (default: standard output)").alias("--output");
  args.option("--jobs", "N", "worker processes (default: the number of cores)").alias("-j");
  args.option("--from", "DIALECT", "the dialect the replies are read as", "auto")
      .choices({"auto", "dlv", "dlv2", "clingo", "core2"});
  args.option("--to", "DIALECT", "the dialect the repairs write (default: the one each reply was read as)")
      .choices({"dlv", "dlv2", "clingo", "core2"});
  args.option("--max-reply-size", "BYTES", "a larger reply is a row 'too-large', not read (suffixes K, M, G)", "1M");
  addLimitFlags(args, "seconds per reply");
  args.positionals("SUITE", "the instructions and their expected sequences", 1);
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  if (args.positional().size() != 1) return args.usageError(context.err, "eval takes exactly one SUITE");
  if (!args.has("--responses"))
    return args.usageError(context.err,
                           "--responses DIR is required (recorded replies; asking a model is not implemented yet)");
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
  const std::string dir = args.value("--responses");
  auto fail = [&](const std::string& message) {
    context.err << "humanav eval: error: " << message << " [io-error]\n";
    return kExitUsage;
  };
  ReadResult read = suite_path == "-" ? readInputStream(context.in, "<stdin>") : readInputFile(suite_path, "the suite");
  if (!read.ok()) return fail(read.message);
  llm::Suite suite = llm::parseSuite(read.text);
  if (!suite.errors.empty()) {
    for (const auto& e : suite.errors)
      context.err << suite_path << (e.line ? ":" + std::to_string(e.line) : std::string()) << ": error: " << e.message
                  << "\n";
    context.err << "humanav eval: the suite has " << suite.errors.size() << " broken line"
                << (suite.errors.size() == 1 ? "" : "s") << "; nothing was evaluated\n";
    return kExitUsage;
  }
  std::string error;
  auto replies = llm::RecordedReplies::open(dir, max_reply, &error);
  if (!replies) return fail("--responses: " + error);
  std::vector<std::string> models = replies->models();
  if (models.empty()) return fail("--responses: '" + dir + "' holds no model directory (DIR/<model>/<id>.md)");
  if (args.has("-o") && args.value("-o") != "-")
    if (auto same = outputIsInput(args.value("-o"), {suite_path})) return fail(*same);

  std::vector<EvalTask> tasks;
  for (const auto& entry : suite.entries)
    for (const auto& model : models) tasks.push_back({&entry, model});
  bool terminal = &context.err == &std::cerr && ::isatty(STDERR_FILENO);
  EvalProgress progress(context.err, terminal, tasks.size());
  std::vector<Json> rows;
  if (args.has("--no-isolation") || std::getenv("HUMANAV_NO_ISOLATION")) {
    rows = runEvalInProcess(tasks, *replies, options, progress);
  } else {
    auto pooled = runEvalPool(tasks, *replies, options, *limits, jobs, progress, &error);
    if (!pooled) return fail(error);
    rows = std::move(*pooled);
  }
  std::string format = args.value("--format");
  std::string text = format == "csv"    ? renderEvalCsv(rows)
                     : format == "json" ? renderEvalJson(suite, rows, models, suite_path, dir)
                                        : renderEvalMarkdown(suite, rows, suite_path, dir);
  if (args.has("-o") && args.value("-o") != "-") {
    if (auto failed = writeFileAtomically(args.value("-o"), text)) return fail(*failed);
  } else {
    context.out << text;
  }
  return kExitOk;
}

const bool registered =
    registerCommand({"eval", "the paper's experiment: assess recorded LLM replies against a suite", runEval});

}  // namespace
}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
