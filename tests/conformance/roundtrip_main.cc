// Round-trip conformance over the examples Debian's gringo package installs (issue 2):
//  1. every .lp parses as clingo with no error (theory atoms may be refused with [theory-unsupported]);
//  2. emit --to clingo has exactly the answer sets of the original, by the clingo binary
//     (optimisation problems: the optimal ones);
//  3. emit --to dlv, parse that as DLV, emit --to clingo: the same answer sets again, or the DLV
//     emitter refuses with [not-expressible].
// Usage: humanav_roundtrip [--examples DIR] [--cases FILE] [--clingo PATH] [--work DIR]
//                          [--timeout SECONDS] [--verbose]
#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "backend/Emitter.h"
#include "frontend/Parser.h"

namespace fs = std::filesystem;
using namespace humanav;

namespace {

struct Options {
  fs::path examples = "/usr/share/doc/gringo/examples";
  fs::path cases;
  std::string clingo = "/usr/bin/clingo";
  fs::path work = fs::temp_directory_path() / "humanav-roundtrip";
  fs::path dlv2_corpus;  // instead of the gringo examples: DLV2's parser tests, read as DLV2
  int timeout = 10;
  bool verbose = false;
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// ---------------------------------------------------------------- the clingo oracle

using AnswerSet = std::vector<std::string>;  // sorted atoms

struct Solved {
  enum class Status { Ok, Timeout, Error } status = Status::Error;
  std::set<AnswerSet> answer_sets;  // for optimisation problems: the optimal ones
  bool optimisation = false;
  std::string error;
};

// Runs `clingo --outf=2 -n0 --opt-mode=optN` under `timeout` (a process limit, not a timed assertion).
Solved solve(const Options& options, const std::vector<fs::path>& files, const std::vector<std::string>& args,
             const fs::path& cwd) {
  std::string command = fmt::format("cd {} && timeout -k 2 {} {} --outf=2 -n0 --opt-mode=optN --warn=none",
                                    shellQuote(cwd.string()), options.timeout, shellQuote(options.clingo));
  for (const std::string& a : args) command += " " + shellQuote(a);
  for (const fs::path& f : files) command += " " + shellQuote(f.string());
  command += " 2>&1";
  Solved solved;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    solved.error = "cannot start clingo";
    return solved;
  }
  std::string output;
  char buffer[65536];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  int status = pclose(pipe);
  int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  if (code == 124 || code == 137) {
    solved.status = Solved::Status::Timeout;
    return solved;
  }
  // clingo's JSON starts at the first '{'; anything before it is a message.
  std::size_t start = output.find('{');
  nlohmann::json json;
  if (start != std::string::npos) json = nlohmann::json::parse(output.substr(start), nullptr, false);
  if (start == std::string::npos || json.is_discarded() || !json.contains("Result") || json["Result"] == "UNKNOWN") {
    solved.error = output.substr(0, output.find('\n', 200) == std::string::npos ? 400 : output.find('\n', 200));
    return solved;
  }
  std::vector<std::pair<std::vector<long long>, AnswerSet>> models;
  for (const auto& call : json["Call"])
    for (const auto& witness : call.value("Witnesses", nlohmann::json::array())) {
      AnswerSet atoms;
      for (const auto& a : witness["Value"]) atoms.push_back(a.get<std::string>());
      std::sort(atoms.begin(), atoms.end());
      std::vector<long long> costs;
      if (witness.contains("Costs")) {
        solved.optimisation = true;
        for (const auto& c : witness["Costs"]) costs.push_back(c.get<long long>());
      }
      models.emplace_back(std::move(costs), std::move(atoms));
    }
  if (solved.optimisation && !models.empty()) {
    // With optN the last model is optimal; earlier ones may be steps of the descent.
    std::vector<long long> best = models.back().first;
    for (auto& [costs, atoms] : models)
      if (costs == best) solved.answer_sets.insert(atoms);
  } else {
    for (auto& [costs, atoms] : models) solved.answer_sets.insert(atoms);
  }
  solved.status = Solved::Status::Ok;
  return solved;
}

// DLV shows by -filter=p,q: keep the atoms whose predicate name is listed.
std::set<AnswerSet> filtered(const std::set<AnswerSet>& sets, const std::vector<std::string>& dlv_options) {
  std::set<std::string> names;
  bool any = false;
  for (const std::string& o : dlv_options)
    if (o.rfind("-filter=", 0) == 0) {
      any = true;
      std::stringstream list(o.substr(8));
      for (std::string name; std::getline(list, name, ',');) names.insert(name);
    }
  if (!any) return sets;
  std::set<AnswerSet> out;
  for (const AnswerSet& s : sets) {
    AnswerSet kept;
    for (const std::string& atom : s) {
      std::string name = atom.substr(atom[0] == '-' ? 1 : 0);
      name = name.substr(0, name.find('('));
      if (names.count(name)) kept.push_back(atom);
    }
    out.insert(kept);
  }
  return out;
}

std::string describeDifference(const std::set<AnswerSet>& expected, const std::set<AnswerSet>& actual) {
  auto show = [](const AnswerSet& s) {
    std::string text = fmt::format("{}", fmt::join(s, " "));
    return text.size() > 300 ? text.substr(0, 300) + " ..." : text;
  };
  std::string out = fmt::format("expected {} answer sets, got {}", expected.size(), actual.size());
  for (const AnswerSet& s : expected)
    if (!actual.count(s)) return out + "; missing: " + show(s);
  for (const AnswerSet& s : actual)
    if (!expected.count(s)) return out + "; extra: " + show(s);
  return out;
}

// ---------------------------------------------------------------- parsing and emitting

struct Parsed {
  ir::Program program;
  std::vector<Diagnostic> diagnostics;
  bool theory = false;
  bool script = false;
  std::size_t errors = 0;
};

std::string describe(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources) {
  std::string out;
  for (const Diagnostic& d : diagnostics) {
    if (d.severity < Severity::Error) continue;
    auto loc = sources.presumedBegin(d.range);
    out += fmt::format("\n      {}:{}:{}: {} [{}]", loc.file, loc.line, loc.column, d.message, diagInfo(d.diag).id);
  }
  return out;
}

Parsed parseFile(SourceManager& sources, FileId file, Dialect dialect, const fs::path& dir) {
  DiagnosticEngine engine(sources);
  frontend::ParseOptions options;
  options.dialect = dialect;
  options.allow_scripts = true;  // kept as opaque blocks; units with scripts are skipped below
  options.include_paths = {dir.string()};
  Parsed parsed;
  parsed.program = frontend::parseProgram(file, sources, engine, options);
  parsed.diagnostics = engine.pending();
  for (const Diagnostic& d : parsed.diagnostics) {
    if (d.diag == DiagId::TheoryUnsupported)
      parsed.theory = true;
    else if (d.severity >= Severity::Error)
      ++parsed.errors;
  }
  for (const ir::Statement& s : parsed.program.statements)
    if (s.kind == ir::StatementKind::Script) parsed.script = true;
  return parsed;
}

struct Unit {
  std::vector<fs::path> files;  // relative to the examples directory
  std::vector<std::string> args;
  std::string name() const {
    std::vector<std::string> parts;
    for (const fs::path& f : files) parts.push_back(f.string());
    return fmt::format("{}", fmt::join(parts, " + "));
  }
};

std::vector<Unit> readCases(const fs::path& path) {
  std::vector<Unit> units;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream words(line);
    Unit unit;
    bool args = false;
    for (std::string w; words >> w;) {
      if (w == "--")
        args = true;
      else if (args)
        unit.args.push_back(w);
      else
        unit.files.emplace_back(w);
    }
    if (!unit.files.empty()) units.push_back(std::move(unit));
  }
  return units;
}

struct Counts {
  std::size_t files = 0, parsed = 0, theory_refused = 0, parse_failed = 0;
  std::size_t units = 0, clingo_equal = 0, clingo_differ = 0, clingo_refused = 0;
  std::size_t dlv_equal = 0, dlv_refused = 0, dlv_failed = 0;
  std::map<std::string, std::size_t> skipped;  // reason -> count
};

// Steps 2 and 3 for one program whose original answer sets are known.
void compareUnit(const Options& options, const ir::Program& program, SourceManager& sources, const Solved& original,
                 const std::vector<std::string>& args, const fs::path& cwd, const std::string& name, std::size_t index,
                 Counts& counts, std::vector<std::string>& failures, bool clingo_may_refuse = false) {
  // 2. clingo -> clingo.
  DiagnosticEngine engine(sources);
  backend::EmitOptions to_clingo;
  to_clingo.target = Dialect::Clingo;
  backend::EmitResult emitted = backend::emit(program, to_clingo, engine);
  fs::path clingo_file = options.work / fmt::format("unit{:03}.clingo.lp", index);
  std::ofstream(clingo_file) << emitted.text;
  if (!emitted.ok) {
    bool named = std::any_of(engine.pending().begin(), engine.pending().end(),
                             [](const Diagnostic& d) { return d.diag == DiagId::NotExpressible; });
    if (clingo_may_refuse && named) {
      ++counts.clingo_refused;
      if (options.verbose) std::cout << "clingo " << name << ": refused" << describe(engine.pending(), sources) << "\n";
      return;
    }
    ++counts.clingo_differ;
    failures.push_back(fmt::format("emit clingo: {}{}", name, describe(engine.pending(), sources)));
    return;
  }
  Solved again = solve(options, {fs::absolute(clingo_file)}, args, cwd);
  if (again.status != Solved::Status::Ok || again.answer_sets != original.answer_sets) {
    ++counts.clingo_differ;
    failures.push_back(fmt::format("clingo round trip: {} ({}): {}", name, clingo_file.string(),
                                   again.status == Solved::Status::Ok
                                       ? describeDifference(original.answer_sets, again.answer_sets)
                                   : again.status == Solved::Status::Timeout ? std::string("timeout")
                                                                             : again.error));
    return;
  }
  ++counts.clingo_equal;

  // 3. clingo -> DLV -> clingo.
  DiagnosticEngine dlv_engine(sources);
  backend::EmitOptions to_dlv;
  to_dlv.target = Dialect::Dlv;
  backend::EmitResult dlv = backend::emit(program, to_dlv, dlv_engine);
  if (!dlv.ok) {
    bool named = std::any_of(dlv_engine.pending().begin(), dlv_engine.pending().end(),
                             [](const Diagnostic& d) { return d.diag == DiagId::NotExpressible; });
    if (named) {
      ++counts.dlv_refused;
      if (options.verbose) {
        const Diagnostic& d = *std::find_if(dlv_engine.pending().begin(), dlv_engine.pending().end(),
                                            [](const Diagnostic& x) { return x.diag == DiagId::NotExpressible; });
        std::cout << "dlv   " << name << ": refused: " << d.message << "\n";
      }
    } else {
      ++counts.dlv_failed;
      failures.push_back(fmt::format("emit dlv failed without [not-expressible]: {}", name));
    }
    return;
  }
  fs::path dlv_file = options.work / fmt::format("unit{:03}.dl", index);
  std::ofstream(dlv_file) << dlv.text;
  FileId dlv_id = sources.addBuffer(dlv_file.string(), dlv.text);
  Parsed back = parseFile(sources, dlv_id, Dialect::Dlv, options.work);
  if (back.errors > 0 || back.theory) {
    ++counts.dlv_failed;
    failures.push_back(
        fmt::format("parse DLV output: {} ({}){}", name, dlv_file.string(), describe(back.diagnostics, sources)));
    return;
  }
  back.program.dialect = Dialect::Dlv;
  DiagnosticEngine back_engine(sources);
  backend::EmitResult back_clingo = backend::emit(back.program, to_clingo, back_engine);
  fs::path back_file = options.work / fmt::format("unit{:03}.dlv.clingo.lp", index);
  std::ofstream(back_file) << back_clingo.text;
  if (!back_clingo.ok) {
    ++counts.dlv_failed;
    failures.push_back(fmt::format("emit DLV output to clingo: {}{}", name, describe(back_engine.pending(), sources)));
    return;
  }
  Solved through = solve(options, {fs::absolute(back_file)}, args, cwd);
  std::set<AnswerSet> through_sets = filtered(through.answer_sets, dlv.dlv_options);
  if (through.status != Solved::Status::Ok || through_sets != original.answer_sets) {
    ++counts.dlv_failed;
    failures.push_back(fmt::format("DLV round trip: {} ({}): {}", name, back_file.string(),
                                   through.status == Solved::Status::Ok
                                       ? describeDifference(original.answer_sets, through_sets)
                                   : through.status == Solved::Status::Timeout ? std::string("timeout")
                                                                               : through.error));
    return;
  }
  ++counts.dlv_equal;
  if (options.verbose) std::cout << "equal " << name << " (clingo and DLV)\n";
}

void printCounts(const Counts& counts) {
  std::size_t skipped = 0;
  for (const auto& [reason, n] : counts.skipped) skipped += n;
  std::cout << fmt::format("units: {} ({} compared, {} skipped)\n", counts.units, counts.units - skipped, skipped);
  for (const auto& [reason, n] : counts.skipped) std::cout << fmt::format("  skipped {}: {}\n", n, reason);
  std::cout << fmt::format("emit --to clingo: {} equal, {} different, {} refused with [not-expressible]\n",
                           counts.clingo_equal, counts.clingo_differ, counts.clingo_refused);
  std::cout << fmt::format("emit --to dlv and back: {} equal, {} refused with [not-expressible], {} failed\n",
                           counts.dlv_equal, counts.dlv_refused, counts.dlv_failed);
}

// DLV2's own parser tests read as DLV2: where clingo accepts the same text, the clingo emission
// must have its answer sets (or be refused), and the DLV emission must read back the same.
int dlv2Corpus(const Options& options) {
  std::error_code error;
  if (!fs::is_directory(options.dlv2_corpus, error) || !fs::exists(options.clingo, error)) {
    std::cout << "SKIP: needs " << options.dlv2_corpus << " and clingo at " << options.clingo << "\n";
    return 77;
  }
  fs::create_directories(options.work, error);
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(options.dlv2_corpus))
    if (entry.is_regular_file() && entry.path().extension() == ".asp") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  Counts counts;
  std::vector<std::string> failures;
  std::size_t index = 0;
  for (const fs::path& file : files) {
    ++counts.units;
    ++index;
    std::string name = file.filename().string();
    auto skip = [&](const std::string& reason) {
      ++counts.skipped[reason];
      if (options.verbose) std::cout << "skip  " << name << ": " << reason << "\n";
    };
    std::string text = readFile(file);
    if (text.find("%*") != std::string::npos) {
      skip("'%*' is a line comment in DLV2 but a block comment in clingo");
      continue;
    }
    SourceManager sources;
    FileId id = sources.addBuffer(file.string(), text);
    Parsed parsed = parseFile(sources, id, Dialect::Dlv2, file.parent_path());
    if (parsed.errors > 0 || parsed.theory) {
      skip("refused in DLV2 mode (conformance.dlv2_corpus reports it)");
      continue;
    }
    Solved original = solve(options, {file}, {}, file.parent_path());
    if (original.status == Solved::Status::Timeout) {
      skip(fmt::format("clingo needs more than {} s", options.timeout));
      continue;
    }
    if (original.status == Solved::Status::Error) {
      skip("clingo 5.4.1 rejects the DLV2 text");
      continue;
    }
    parsed.program.dialect = Dialect::Dlv2;
    compareUnit(options, parsed.program, sources, original, {}, file.parent_path(), name, index, counts, failures,
                true);
  }
  for (const std::string& f : failures) std::cout << "FAIL " << f << "\n";
  printCounts(counts);
  return failures.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "missing value for " << a << "\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--examples")
      options.examples = value();
    else if (a == "--cases")
      options.cases = value();
    else if (a == "--clingo")
      options.clingo = value();
    else if (a == "--work")
      options.work = value();
    else if (a == "--timeout")
      options.timeout = std::stoi(value());
    else if (a == "--verbose")
      options.verbose = true;
    else if (a == "--dlv2-corpus")
      options.dlv2_corpus = value();
    else {
      std::cerr << "unknown option " << a << "\n";
      return 2;
    }
  }
  std::error_code error;
  if (!options.dlv2_corpus.empty()) return dlv2Corpus(options);
  if (!fs::is_directory(options.examples, error) || !fs::exists(options.clingo, error)) {
    std::cout << "SKIP: needs the gringo examples in " << options.examples << " and clingo at " << options.clingo
              << "\n";
    return 77;
  }
  fs::create_directories(options.work, error);

  std::vector<fs::path> all;
  for (const auto& entry : fs::recursive_directory_iterator(options.examples))
    if (entry.is_regular_file() && entry.path().extension() == ".lp")
      all.push_back(fs::relative(entry.path(), options.examples));
  std::sort(all.begin(), all.end());

  Counts counts;
  bool failed = false;
  std::vector<std::string> failures;

  // 1. Every file parses on its own.
  std::map<fs::path, Parsed> parsed_files;
  SourceManager file_sources;
  for (const fs::path& rel : all) {
    ++counts.files;
    fs::path abs = options.examples / rel;
    FileId id = file_sources.addBuffer(abs.string(), readFile(abs));
    Parsed p = parseFile(file_sources, id, Dialect::Clingo, abs.parent_path());
    if (p.errors > 0) {
      ++counts.parse_failed;
      failures.push_back(fmt::format("parse: {}{}", rel.string(), describe(p.diagnostics, file_sources)));
    } else if (p.theory) {
      ++counts.theory_refused;
    } else {
      ++counts.parsed;
    }
    parsed_files.emplace(rel, std::move(p));
  }

  // 2 and 3. Units: the listed groups, and every file that no group names.
  std::vector<Unit> units = options.cases.empty() ? std::vector<Unit>{} : readCases(options.cases);
  std::set<fs::path> grouped;
  for (const Unit& u : units)
    for (const fs::path& f : u.files) grouped.insert(f);
  for (const fs::path& rel : all)
    if (!grouped.count(rel)) units.push_back(Unit{{rel}, {}});

  std::size_t index = 0;
  for (const Unit& unit : units) {
    ++counts.units;
    ++index;
    auto skip = [&](const std::string& reason) {
      ++counts.skipped[reason];
      if (options.verbose) std::cout << "skip  " << unit.name() << ": " << reason << "\n";
    };
    bool missing = false, script = false, theory = false, errors = false;
    for (const fs::path& f : unit.files) {
      auto it = parsed_files.find(f);
      if (it == parsed_files.end()) {
        missing = true;
        continue;
      }
      script = script || it->second.script;
      theory = theory || it->second.theory;
      errors = errors || it->second.errors > 0;
    }
    if (missing) {
      failures.push_back(fmt::format("cases: {} names a file that does not exist", unit.name()));
      continue;
    }
    if (script) {
      skip("uses #script");
      continue;
    }
    if (theory) {
      skip("uses theory atoms (refused with [theory-unsupported])");
      continue;
    }
    if (errors) {
      skip("does not parse (reported above)");
      continue;
    }

    std::vector<fs::path> abs_files;
    for (const fs::path& f : unit.files) abs_files.push_back(options.examples / f);
    fs::path cwd = abs_files[0].parent_path();
    Solved original = solve(options, abs_files, unit.args, cwd);
    if (original.status == Solved::Status::Timeout) {
      skip(fmt::format("clingo needs more than {} s", options.timeout));
      continue;
    }
    if (original.status == Solved::Status::Error) {
      skip("clingo 5.4.1 rejects the original");
      if (options.verbose) std::cout << "      " << original.error << "\n";
      continue;
    }

    // The unit's files parsed together into one program, in order.
    SourceManager sources;
    ir::Program program;
    program.dialect = Dialect::Clingo;
    for (const fs::path& f : abs_files) {
      FileId id = sources.addBuffer(f.string(), readFile(f));
      Parsed p = parseFile(sources, id, Dialect::Clingo, f.parent_path());
      // clingo reads every file from `#program base`: the next file must not land in the
      // previous file's last program part.
      bool in_part = std::any_of(program.statements.begin(), program.statements.end(),
                                 [](const ir::Statement& s) { return s.kind == ir::StatementKind::Program; });
      if (in_part) {
        ir::Statement base;
        base.kind = ir::StatementKind::Program;
        base.data = ir::ProgramPart{Symbol::intern("base"), {}};
        program.statements.push_back(std::move(base));
      }
      for (ir::Statement& s : p.program.statements) program.statements.push_back(std::move(s));
      program.features.merge(p.program.features);
    }

    compareUnit(options, program, sources, original, unit.args, cwd, unit.name(), index, counts, failures);
  }

  for (const std::string& f : failures) std::cout << "FAIL " << f << "\n";
  failed = !failures.empty();
  std::cout << fmt::format("files: {} ({} parsed, {} refused as theory, {} failed to parse)\n", counts.files,
                           counts.parsed, counts.theory_refused, counts.parse_failed);
  printCounts(counts);
  return failed ? 1 : 0;
}
