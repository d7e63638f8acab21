#include "cli/CheckRun.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

#include "cli/KbFlags.h"
#include "ir/Split.h"
#include "kb/KnowledgeBase.h"
#include "passes/Registry.h"

namespace humanav::cli {

namespace {
// "a,b" and "--passes a --passes b" alike; empty items ("a,,b", "a,") are dropped.
std::vector<std::string> splitCommas(const std::vector<std::string>& values) {
  std::vector<std::string> result;
  for (const auto& value : values)
    for (std::string_view item : ir::splitSkipEmpty(value, ',')) result.emplace_back(item);
  return result;
}
}  // namespace

void addCheckFlags(ArgParser& args) {
  args.option("--to", "DIALECT", "the dialect the program is meant for (dialect-mixing reports what it cannot read)")
      .choices({"dlv", "dlv2", "clingo", "core2"});
  args.option("--kb", "builtin|FILE",
              "check names and sorts against a knowledge base: the built-in handbook or a file (default: none, a "
              "general ASP lint)");
  args.option("--horizon", "N", "junctions ahead (default: not bounded)");
  args.repeated("--scenario", "FILE", "sensor facts: ASP facts or JSON lines (read and checked)");
  args.repeated("--passes", "A,B", "run only these checks (names as in --list-passes); 'none' only parses");
  args.repeated("--disable-pass", "NAME", "do not run the check NAME");
  args.flag("--time-passes", "print the time each check took to standard error");
  args.flag("--list-passes", "print the available checks and exit");
}

std::optional<CheckFlags> readCheckFlags(const ArgParser& args, std::ostream& err) {
  CheckFlags flags;
  if (args.has("--to")) flags.target = parseDialect(args.value("--to"));
  flags.kb = args.value("--kb");
  if (args.has("--kb") && flags.kb.empty()) {
    args.usageError(err, "--kb needs 'builtin' or a file name");
    return std::nullopt;
  }
  if (args.has("--horizon")) {
    auto value = parseCount(args.value("--horizon"));
    if (!value || *value < 1 || *value > 10000) {
      args.usageError(err, "--horizon needs a number of junctions from 1 to 10000");
      return std::nullopt;
    }
    flags.horizon = static_cast<int>(*value);
  }
  flags.scenarios = args.values("--scenario");
  flags.passes.only = splitCommas(args.values("--passes"));
  if (flags.passes.only.size() > 1 &&
      std::find(flags.passes.only.begin(), flags.passes.only.end(), "none") != flags.passes.only.end()) {
    std::string given;
    for (const auto& name : flags.passes.only) given += (given.empty() ? "" : ",") + name;
    args.usageError(err, "--passes none (only parse) cannot be combined with checks, got '" + given +
                             "'; give --passes none alone, or only the checks to run");
    return std::nullopt;
  }
  flags.passes.disabled = splitCommas(args.values("--disable-pass"));
  flags.passes.time_passes = args.has("--time-passes");
  flags.list_passes = args.has("--list-passes");
  return flags;
}

void listPasses(std::ostream& out) {
  for (const auto& entry : passes::checkRegistry().entries()) {
    out << entry.name() << "  " << entry.description();
    if (entry.reports.size() > 1) {
      out << " (also";
      for (std::size_t i = 1; i < entry.reports.size(); ++i) out << " " << diagInfo(entry.reports[i]).id;
      out << ")";
    }
    out << "\n";
  }
}

namespace {
// `inputs` gives the buffer of input i (nullopt: it could not be read, already reported).
CheckRun runChecksOn(Session& session, const CheckFlags& flags, std::size_t count,
                     const std::function<std::optional<FileId>(std::size_t)>& inputs, bool keep_program,
                     bool solver_checks) {
  CheckRun run;
  passes::PassManagerOptions options = flags.passes;
  options.diagnostics = &session.options().diagnostics;
  std::vector<std::string> unknown;
  std::optional<passes::PassManager> manager = passes::PassManager::create(options, &unknown);
  if (!manager) {
    std::string names;
    for (const auto& name : unknown) names += (names.empty() ? "" : ", ") + name;
    session.context().err << "humanav check: unknown check(s): " << names << " (see --list-passes)\n";
    run.usage_failed = true;
    return run;
  }

  if (flags.kb == "builtin") {
    run.knowledge = passes::Knowledge::builtin();
  } else if (!flags.kb.empty()) {
    std::error_code error;
    if (std::filesystem::is_directory(flags.kb, error)) {
      session.diagnostics().report(DiagId::IoError, {},
                                   "cannot read the knowledge base '" + flags.kb + "': it is a directory");
      run.io_failed = true;
      return run;
    }
    auto program = kb::loadHandbook(session.sources(), session.diagnostics(), flags.kb, Dialect::Auto);
    if (!program) {
      run.io_failed = true;
      return run;
    }
    run.knowledge = passes::Knowledge::fromProgram(*program, flags.kb);
  }
  kb::ScenarioOptions scenario_options;
  scenario_options.horizon = flags.horizon;
  scenario_options.dialect = session.options().parse.dialect;
  for (const auto& path : flags.scenarios) {
    auto scenario = kb::loadScenarioFile(path, session.sources(), session.diagnostics(), scenario_options);
    if (!scenario) {
      run.io_failed = true;
      continue;
    }
    run.scenarios.push_back(std::move(*scenario));
  }

  passes::AnalysisManager analyses;
  passes::PassContext context(session.sources(), session.diagnostics(), analyses);
  context.dialect = context.requested = session.options().parse.dialect;
  context.target = flags.target;
  context.knowledge = run.knowledge ? &*run.knowledge : nullptr;
  context.horizon = flags.horizon;
  context.allow_scripts = session.options().parse.allow_scripts;
  manager->initialize(context);
  const bool keep = keep_program || manager->needsProgram();
  const bool check = !manager->empty();

  for (std::size_t i = 0; i < count; ++i) {
    std::optional<FileId> file = inputs(i);
    if (!file) {
      run.io_failed = true;
      continue;
    }
    auto parsed = session.parseStreaming(*file, std::nullopt, [&](ir::Statement&& statement) {
      if (check) manager->runOnStatement(statement, context);
      if (keep) {
        run.program.features.merge(statement.features);
        run.program.statements.push_back(std::move(statement));
      }
    });
    if (parsed && run.program.dialect == Dialect::Auto) run.program.dialect = parsed->summary.dialect;
    if (parsed && context.dialect == Dialect::Auto) context.dialect = parsed->summary.dialect;
  }
  manager->finish(context);
  // The solver-backed checks: with --kb and a program without errors, the KB problems (one per
  // scenario) holding the whole program (cli/KbFlags.h).
  std::optional<KbSetup> setup;
  if (solver_checks && keep && run.knowledge && !session.diagnostics().hasErrors() && !run.io_failed) {
    KbRequest request;
    request.kb = flags.kb;
    request.horizon = horizonOf(flags.horizon, run.program);
    for (std::size_t i = 0; i < run.scenarios.size() && i < flags.scenarios.size(); ++i)
      request.scenarios.emplace_back(flags.scenarios[i], sensorFacts(run.scenarios[i]));
    setup = loadKbSetup(session, run.program, request);
    if (setup) context.solver = &setup->solverContext();
    if (setup && flags.solver_time_limit) setup->solverContext().options.time_limit_seconds = *flags.solver_time_limit;
  }
  if (keep) manager->runOnProgram(run.program, context);
  context.solver = nullptr;
  if (flags.passes.time_passes) run.timings = manager->timings();
  return run;
}
}  // namespace

CheckRun runChecks(Session& session, const CheckFlags& flags, const std::vector<std::string>& paths,
                   bool keep_program) {
  return runChecksOn(
      session, flags, paths.size(), [&](std::size_t i) { return session.read(paths[i]); }, keep_program, true);
}

CheckRun runChecksOnBuffers(Session& session, const CheckFlags& flags, const std::vector<FileId>& files,
                            bool keep_program, bool solver_checks) {
  return runChecksOn(
      session, flags, files.size(), [&](std::size_t i) { return std::optional<FileId>(files[i]); }, keep_program,
      solver_checks);
}

void printTimings(const std::vector<passes::PassTiming>& timings, std::ostream& err) {
  double total = 0;
  for (const auto& t : timings) total += t.seconds;
  err << "===-------------------------------------------------------------------------===\n"
      << "                          humanav check: time per check\n"
      << "===-------------------------------------------------------------------------===\n";
  err << fmt::format("  {:>10}  {:>6}  {}\n", "wall (ms)", "%", "check");
  for (const auto& t : timings)
    err << fmt::format("  {:>10.3f}  {:>5.1f}%  {}\n", t.seconds * 1e3, total > 0 ? 100.0 * t.seconds / total : 0.0,
                       t.name);
  err << fmt::format("  {:>10.3f}  {:>5.1f}%  total\n", total * 1e3, 100.0);
}

}  // namespace humanav::cli
