// `humanav fix`: applies the repairs that keep the meaning and writes the repaired program. The
// engine is the library's (passes/Repair.h: text repairs to a fixpoint, IR repairs, the dialect
// rewrite, the re-check); this file is its flags and its printing. Exit 0 when no error is left, 1
// when some are (the program is still written), 2 for usage and I/O errors.
#ifdef HUMANAV_HAVE_PLANNER
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "cli/KbFlags.h"
#include "cli/OutputFile.h"
#include "cli/UnifiedDiff.h"
#include "kb/KnowledgeBase.h"
#include "passes/Repair.h"

namespace humanav::cli {
namespace {
using Json = nlohmann::ordered_json;
}  // namespace

int runFix(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("fix", "humanav fix [--to D] [--kb builtin|FILE] [-o OUT | --in-place] [--dry-run] FILE",
                 "Repairs what can be repaired without changing the meaning and writes the program: cuts the\n"
                 "code out of an LLM reply, rewrites it in the target dialect, adds missing periods, turns\n"
                 "Prolog's is, \\=, \\+ and =< into ASP, and (with --kb) renames a predicate to the one KB\n"
                 "predicate that fits, and removes duplicates, unused rules and subsumed constraints when the\n"
                 "solver proves the answer sets unchanged. One line per change on standard error; the\n"
                 "diagnostics left afterwards follow. Exit status: 0 no error left, 1 errors left (the\n"
                 "program is still written), 2 usage or I/O error.");
  args.option("--to", "DIALECT", "the dialect to write (default: the one the input was read as)")
      .choices({"clingo", "dlv", "dlv2", "core2"});
  args.option("-o", "OUT", "write the repaired program to OUT (default: standard output)").alias("--output");
  args.flag("--in-place", "write the repaired program over FILE (a temporary file, then rename)");
  args.flag("--dry-run", "print a unified diff of the repair and write nothing");
  addKbFlags(args, "");
  addInputFlags(args);
  args.positionals("FILE", "the program or LLM reply to repair; '-' reads standard input", 1);
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  if (args.positional().size() != 1) return args.usageError(context.err, "fix takes exactly one FILE");
  const std::string path = args.positional().front();
  if (args.has("-o") && args.has("--in-place"))
    return args.usageError(context.err, "-o and --in-place exclude each other");
  if (args.has("--in-place") && path == "-")
    return args.usageError(context.err, "--in-place needs a file, not standard input");
  auto given_horizon = kbHorizonFlag(args);
  if (!given_horizon)
    return args.usageError(
        context.err, "--horizon needs a number of junctions from 1 to 10000, got '" + args.value("--horizon") + "'");
  auto input = readInputFlags(args, context.err);
  if (!input) return kExitUsage;
  passes::RepairOptions options;
  if (args.has("--to")) options.target = parseDialect(args.value("--to"));
  const bool with_kb = args.has("--kb") && !args.value("--kb").empty();
  options.parse = input->parse;
  options.reply = input->reply == ReplyMode::Always  ? passes::ReplyDetection::Always
                  : input->reply == ReplyMode::Never ? passes::ReplyDetection::Never
                                                     : passes::ReplyDetection::Detect;
  options.horizon = *given_horizon;
  options.diagnostic_options = &input->diagnostics;

  bool json = input->diagnostics_format == DiagnosticFormat::Json;
  std::ostringstream captured;
  Session session(context, *input);
  if (json)
    session.useJsonOutput(captured);
  else if (input->diagnostics_format == DiagnosticFormat::Sarif)
    session.useSarifOutput(context.err);
  std::vector<passes::RepairChange> changes;
  auto finish = [&](int code) {
    if (!json) {
      for (const auto& c : changes) context.err << passes::repairChangeText(c) << "\n";
      session.finish();
      return code;
    }
    session.finish();
    Json doc = Json::parse(captured.str(), nullptr, false);
    Json out;
    out["changes"] = Json::array();
    for (const auto& c : changes) out["changes"].push_back(passes::repairChangeJson(c));
    out["diagnostics"] = doc.is_discarded() ? Json::array() : doc["diagnostics"];
    out["errors"] = doc.is_discarded() ? Json(0) : doc["errors"];
    out["warnings"] = doc.is_discarded() ? Json(0) : doc["warnings"];
    context.err << out.dump() << "\n";
    return code;
  };

  std::error_code ec;
  if (path != "-" && std::filesystem::is_directory(path, ec)) {
    session.diagnostics().report(DiagId::IoError, {}, "cannot read '" + path + "': it is a directory");
    return finish(kExitUsage);
  }
  auto file = session.read(path);
  if (!file) return finish(kExitUsage);
  const std::string original(session.sources().text(*file));
  // The knowledge the static checks use for names and sorts (--kb).
  std::optional<passes::Knowledge> knowledge;
  if (with_kb) {
    if (args.value("--kb") == "builtin") {
      knowledge = passes::Knowledge::builtin();
    } else {
      auto kb_program = kb::loadHandbook(session.sources(), session.diagnostics(), args.value("--kb"), Dialect::Auto);
      if (!kb_program) return finish(kExitUsage);
      knowledge = passes::Knowledge::fromProgram(*kb_program, args.value("--kb"));
    }
  }
  options.knowledge = knowledge ? &*knowledge : nullptr;
  options.kb_request = [&](int horizon) { return kbRequestFromFlags(args, session, horizon); };

  // 1-3. Text repairs to a fixpoint, IR repairs, the program in the target dialect.
  passes::RepairResult repaired = passes::repair(*file, session.sources(), session.diagnostics(), options);
  changes = repaired.changes;
  if (repaired.failure == passes::RepairResult::Failure::NoCode) return finish(kExitErrors);
  if (repaired.failure == passes::RepairResult::Failure::KbRequest) return finish(kExitUsage);
  const std::string& output = repaired.text;

  // 4. Write (or diff), then check the result again.
  std::string out_name = args.has("-o") ? args.value("-o") : args.has("--in-place") ? path : std::string("<repaired>");
  if (args.has("--dry-run")) {
    context.out << unifiedDiff(original, output, path, path + " (repaired)");
  } else if ((args.has("-o") && out_name != "-") || args.has("--in-place")) {
    if (args.has("-o")) {
      // -o over the input, the KB or the scenario (the same file, a symlink or a hard link) would
      // lose it.
      if (auto same = clobberProblem(args, {"-o"}, {"--kb", "--scenario"}, true)) {
        session.diagnostics().report(DiagId::IoError, {}, *same);
        return finish(kExitUsage);
      }
    }
    if (auto failed = writeFileAtomically(out_name, output)) {
      session.diagnostics().report(DiagId::IoError, {}, *failed);
      return finish(kExitUsage);
    }
  } else {
    context.out << output;
  }
  FileId result = session.sources().addBuffer(out_name, output, Origin::User);
  bool errors_left = passes::checkRepaired(repaired, result, session.sources(), session.diagnostics(), options) > 0;
  return finish(errors_left ? kExitErrors : kExitOk);
}

namespace {
const bool registered = registerCommand({"fix", "repair a program or LLM reply without changing its meaning", runFix});
}  // namespace

}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
