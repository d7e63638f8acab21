// Runs one golden case through the real `humanav` binary and compares with what the case expects.
//
//   golden_runner HUMANAV CASE_FILE [CLINGO]
//
// With CLINGO (the clingo binary), the answer sets of a case with a .sol sidecar are also checked
// against clingo solving humanav's emitted clingo program.
//
// Expectations live in the case file's own comments (any comment syntax; the runner scans lines):
//   expected-error {{text}} [id]        on this line
//   expected-warning@+1 {{text}}        on the next line (@-1: previous, @3: line 3, @*: anywhere,
//                                       also for diagnostics without a location or in other files)
//   expected-error@other.jsonl:2 {{..}} on line 2 of another file the command reads
//   expected-note@... {{text}} [id]     notes are only checked when the case expects at least one
//   expected-no-diagnostics             nothing at all may be reported
//   humanav-command: emit --to dlv      run this command instead of `check` (diagnostics as JSON)
//   humanav-args: --from dlv            extra arguments, before the file name
//   humanav-exit: 2                     the exit status (default: 1 with expected errors, else 0)
//   humanav-env: NAME=VALUE ...         environment variables of the diagnostics run (e.g. an API key)
// `{{text}}` must be contained in the message; `[id]`, when given, must equal the id.
//
// Sidecars next to NAME.EXT (compared exactly when present):
//   NAME.clingo.lp  output of `humanav emit --to clingo`
//   NAME.dl         output of `humanav emit --to dlv` (only when the case itself is not a .dl file)
//   NAME.sol        answer sets of `humanav solve -n 0`: one per line, atoms sorted, lines sorted;
//                   "UNSATISFIABLE" when there is none
// HUMANAV_UPDATE_GOLDEN=1 rewrites the sidecars that exist with the current output, never the case.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Expectation {
  std::string severity;
  std::optional<std::uint32_t> line;  // nullopt: @* (anywhere)
  std::string file;                   // empty: the case file itself (@other.jsonl:3 names another)
  std::string text;
  std::string id;
  std::uint32_t written_at = 0;
  bool matched = false;
};

struct CaseSpec {
  std::vector<Expectation> expectations;
  bool expect_nothing = false;
  std::vector<std::string> command = {"check"};
  std::vector<std::string> args;
  std::vector<std::string> env;  // NAME=VALUE, for the diagnostics run
  std::optional<int> exit_code;
  std::vector<std::string> fix_args;     // humanav-fix-args: for the NAME.fixed sidecar
  std::vector<std::string> verify_args;  // humanav-verify-args: narrow verify's scope (e.g. --horizon 2)
  std::string expect;                    // humanav-expect: the sequence `verify` must call NAME.fixed correct for
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream all;
  all << in.rdbuf();
  return all.str();
}

std::vector<std::string> splitWords(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// The text after `marker` up to the end of the line or an HTML comment's end.
std::string directive(const std::string& line, const std::string& marker) {
  std::string rest = line.substr(line.find(marker) + marker.size());
  if (auto end = rest.find("-->"); end != std::string::npos) rest = rest.substr(0, end);
  return rest;
}

CaseSpec readSpec(const std::string& text) {
  CaseSpec spec;
  static const std::regex expectation(
      R"(expected-(error|warning|note)(@(\*|[+-]?[0-9]+|[A-Za-z0-9_./-]+:[0-9]+))?\s*\{\{(.*?)\}\}(\s*\[([A-Za-z0-9_-]+)\])?)");
  std::istringstream in(text);
  std::uint32_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.find("expected-no-diagnostics") != std::string::npos) spec.expect_nothing = true;
    if (line.find("humanav-command:") != std::string::npos)
      spec.command = splitWords(directive(line, "humanav-command:"));
    if (line.find("humanav-args:") != std::string::npos) spec.args = splitWords(directive(line, "humanav-args:"));
    if (line.find("humanav-env:") != std::string::npos) spec.env = splitWords(directive(line, "humanav-env:"));
    if (line.find("humanav-exit:") != std::string::npos) spec.exit_code = std::stoi(directive(line, "humanav-exit:"));
    if (line.find("humanav-fix-args:") != std::string::npos)
      spec.fix_args = splitWords(directive(line, "humanav-fix-args:"));
    if (line.find("humanav-verify-args:") != std::string::npos)
      spec.verify_args = splitWords(directive(line, "humanav-verify-args:"));
    if (line.find("humanav-expect:") != std::string::npos) {
      auto words = splitWords(directive(line, "humanav-expect:"));
      if (!words.empty()) spec.expect = words.front();
    }
    for (std::sregex_iterator it(line.begin(), line.end(), expectation), end; it != end; ++it) {
      const std::smatch& m = *it;
      Expectation e;
      e.severity = m[1];
      e.written_at = number;
      std::string where = m[3];
      if (where == "*") {
        e.line = std::nullopt;
      } else if (auto colon = where.rfind(':'); colon != std::string::npos) {
        e.file = where.substr(0, colon);
        e.line = static_cast<std::uint32_t>(std::stoi(where.substr(colon + 1)));
      } else if (where.empty()) {
        e.line = number;
      } else if (where[0] == '+' || where[0] == '-') {
        e.line = static_cast<std::uint32_t>(static_cast<int>(number) + std::stoi(where));
      } else {
        e.line = static_cast<std::uint32_t>(std::stoi(where));
      }
      e.text = m[4];
      e.id = m[6];
      spec.expectations.push_back(e);
    }
  }
  return spec;
}

std::string quote(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Run {
  int status = -1;
  std::string out;
  std::string err;
};

// Runs the command in `directory`; stdout and stderr are kept apart.
Run run(const std::vector<std::string>& argv, const fs::path& directory) {
  fs::path err_file = fs::temp_directory_path() / ("humanav-golden-" + std::to_string(::getpid()) + ".err");
  std::string command = "cd " + quote(directory.string()) + " &&";
  for (const auto& word : argv) command += " " + quote(word);
  command += " 2>" + quote(err_file.string()) + " </dev/null";
  Run result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  char chunk[65536];
  for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, pipe)) > 0;) result.out.append(chunk, n);
  int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  result.err = readFile(err_file);
  fs::remove(err_file);
  return result;
}

// The answer sets of a `solve --format json` document, in the .sol layout.
std::string solutionsOf(const nlohmann::json& doc) {
  if (doc.value("Result", "") == "UNSATISFIABLE") return "UNSATISFIABLE\n";
  std::vector<std::string> lines;
  for (const auto& call : doc.at("Call"))
    if (call.contains("Witnesses"))
      for (const auto& witness : call.at("Witnesses")) {
        std::vector<std::string> atoms = witness.at("Value").get<std::vector<std::string>>();
        std::sort(atoms.begin(), atoms.end());
        std::string line;
        for (const auto& atom : atoms) line += (line.empty() ? "" : " ") + atom;
        lines.push_back(line);
      }
  std::sort(lines.begin(), lines.end());
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

bool compareSidecar(const fs::path& sidecar, const std::string& actual, bool update, int& failures) {
  if (!fs::exists(sidecar)) return true;
  std::string expected = readFile(sidecar);
  if (expected == actual) return true;
  if (update) {
    std::ofstream(sidecar, std::ios::binary | std::ios::trunc) << actual;
    std::cout << "updated " << sidecar.filename().string() << "\n";
    return true;
  }
  ++failures;
  std::cout << "FAIL: " << sidecar.filename().string() << " differs.\n--- expected\n"
            << expected << "--- actual\n"
            << actual << "---\n(HUMANAV_UPDATE_GOLDEN=1 rewrites it)\n";
  return false;
}

// The clingo binary as the oracle: it solves humanav's own clingo output with the reasoning mode
// humanav used, and must find the same answer sets (optimal ones for optimisation problems, the
// final consequences for brave/cautious reasoning).
void checkWithClingo(const std::string& clingo, const fs::path& humanav, const CaseSpec& spec, const std::string& name,
                     const fs::path& directory, const nlohmann::json& ours_doc, const std::string& ours,
                     int& failures) {
  std::vector<std::string> emit = {humanav.string(), "emit", "--to", "clingo", "-o", name + ".oracle.tmp"};
  emit.insert(emit.end(), spec.args.begin(), spec.args.end());
  emit.push_back(name);
  if (run(emit, directory).status != 0) return;  // the emit sidecar check reports emit failures
  const nlohmann::json& models = ours_doc.at("Models");
  std::vector<std::string> solve = {clingo, "-n", "0", "--outf=2"};
  bool consequences = models.contains("Brave") || models.contains("Cautious");
  bool optimising = models.contains("Optimum");
  if (models.contains("Brave")) solve.emplace_back("--enum-mode=brave");
  if (models.contains("Cautious")) solve.emplace_back("--enum-mode=cautious");
  if (optimising) solve.emplace_back("--opt-mode=optN");
  solve.push_back(name + ".oracle.tmp");
  Run r = run(solve, directory);
  fs::remove(directory / (name + ".oracle.tmp"));
  nlohmann::json doc = nlohmann::json::parse(r.out, nullptr, false);
  if (doc.is_discarded()) {
    ++failures;
    std::cout << "FAIL: clingo did not answer in JSON:\n" << r.out << r.err;
    return;
  }
  // Keep what humanav prints: the final consequence set, or only the optimal witnesses.
  for (auto& call : doc["Call"]) {
    if (!call.contains("Witnesses")) continue;
    nlohmann::json& witnesses = call["Witnesses"];
    nlohmann::json kept = nlohmann::json::array();
    if (consequences && !witnesses.empty()) kept.push_back(witnesses.back());
    for (const auto& w : witnesses)
      if (!consequences &&
          (!optimising || w.value("Costs", nlohmann::json()) == doc["Models"].value("Costs", nlohmann::json())))
        kept.push_back(w);
    witnesses = kept;
  }
  // optN reports the first optimum twice (once when found, once when enumerated): compare sets.
  std::string theirs;
  std::istringstream lines(solutionsOf(doc));
  std::string previous = "\n";
  for (std::string line; std::getline(lines, line);)
    if (line != previous) theirs += (previous = line) + "\n";
  if (theirs != ours) {
    ++failures;
    std::cout << "FAIL: the clingo binary finds other answer sets.\n--- clingo\n"
              << theirs << "--- humanav\n"
              << ours << "---\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::cerr << "usage: golden_runner HUMANAV CASE_FILE [CLINGO]\n";
    return 2;
  }
  fs::path humanav = fs::absolute(argv[1]);
  fs::path case_path = fs::absolute(argv[2]);
  fs::path directory = case_path.parent_path();
  std::string name = case_path.filename().string();
  std::string text = readFile(case_path);
  CaseSpec spec = readSpec(text);
  bool update = std::getenv("HUMANAV_UPDATE_GOLDEN") && std::string(std::getenv("HUMANAV_UPDATE_GOLDEN")) == "1";
  int failures = 0;

  if (spec.command.empty()) spec.command = {"check"};
  if (!spec.expect_nothing && spec.expectations.empty()) {
    std::cout << "FAIL: " << name << " has no expectations (write expected-no-diagnostics if none)\n";
    return 1;
  }

  // 1. Diagnostics, as JSON.
  // The format flag goes right after the subcommand, so that the case's own flags may end with one
  // that takes the case file as its value (`--constraints`).
  // check and gate print their diagnostics on standard output with --format json; the others on
  // standard error with --diagnostics-format json.
  bool is_check = spec.command.front() == "check" || spec.command.front() == "gate";
  std::vector<std::string> command;
  if (!spec.env.empty()) {
    command.push_back("env");
    command.insert(command.end(), spec.env.begin(), spec.env.end());
  }
  command.insert(command.end(), {humanav.string(), spec.command.front()});
  if (is_check)
    command.insert(command.end(), {"--format", "json"});
  else
    command.insert(command.end(), {"--diagnostics-format", "json"});
  command.insert(command.end(), spec.command.begin() + 1, spec.command.end());
  command.insert(command.end(), spec.args.begin(), spec.args.end());
  command.push_back(name);
  Run diagnosed = run(command, directory);
  const std::string& document = is_check ? diagnosed.out : diagnosed.err;
  nlohmann::json parsed = nlohmann::json::parse(document, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded() || !parsed.contains("diagnostics")) {
    std::cout << "FAIL: no JSON diagnostics from:";
    for (const auto& w : command) std::cout << " " << w;
    std::cout << "\nexit " << diagnosed.status << "\nstdout:\n"
              << diagnosed.out << "\nstderr:\n"
              << diagnosed.err << "\n";
    return 1;
  }
  bool checks_notes = std::any_of(spec.expectations.begin(), spec.expectations.end(),
                                  [](const Expectation& e) { return e.severity == "note"; });
  bool any_error_expected = std::any_of(spec.expectations.begin(), spec.expectations.end(),
                                        [](const Expectation& e) { return e.severity == "error"; });
  for (const auto& d : parsed.at("diagnostics")) {
    std::string severity = d.value("severity", "");
    if (severity == "fatal error") severity = "error";
    if (severity == "note" && !checks_notes) continue;
    std::string file = d["file"].is_string() ? d["file"].get<std::string>() : "";
    std::optional<std::uint32_t> line;
    if (d["line"].is_number()) line = d["line"].get<std::uint32_t>();
    std::string message = d.value("message", "");
    std::string id = d.value("id", "");
    auto match = std::find_if(spec.expectations.begin(), spec.expectations.end(), [&](const Expectation& e) {
      bool same_place = !e.line || (e.line == line && file == (e.file.empty() ? name : e.file));
      return !e.matched && e.severity == severity && same_place && message.find(e.text) != std::string::npos &&
             (e.id.empty() || e.id == id);
    });
    if (match != spec.expectations.end()) {
      match->matched = true;
      continue;
    }
    ++failures;
    std::cout << "FAIL: unexpected " << severity << " at " << (file.empty() ? "<no file>" : file) << ":"
              << (d["line"].is_number() ? std::to_string(d["line"].get<int>()) : "?") << ": " << message << " [" << id
              << "]\n";
  }
  for (const auto& e : spec.expectations) {
    if (e.matched) continue;
    ++failures;
    std::cout << "FAIL: expected " << e.severity << " (written on line " << e.written_at << ") at "
              << (e.line ? (e.file.empty() ? "" : e.file + " ") + "line " + std::to_string(*e.line)
                         : std::string("any line"))
              << ": {{" << e.text << "}}" << (e.id.empty() ? "" : " [" + e.id + "]") << " was not reported\n";
  }
  int expected_exit = spec.exit_code.value_or(any_error_expected ? 1 : 0);
  if (diagnosed.status != expected_exit) {
    ++failures;
    std::cout << "FAIL: exit status " << diagnosed.status << ", expected " << expected_exit << "\n";
  }

  // 2. Sidecars.
  fs::path stem = directory / case_path.stem();
  auto emitted = [&](const std::string& target) {
    std::vector<std::string> c = {humanav.string(), "emit", "--to", target};
    c.insert(c.end(), spec.args.begin(), spec.args.end());
    c.push_back(name);
    Run r = run(c, directory);
    if (r.status != 0) std::cout << "emit --to " << target << " exited " << r.status << ":\n" << r.err;
    return r.out;
  };
  if (fs::exists(stem.string() + ".clingo.lp"))
    compareSidecar(stem.string() + ".clingo.lp", emitted("clingo"), update, failures);
  if (case_path.extension() != ".dl" && fs::exists(stem.string() + ".dl"))
    compareSidecar(stem.string() + ".dl", emitted("dlv"), update, failures);
  if (fs::exists(stem.string() + ".sol")) {
    std::vector<std::string> c = {humanav.string(), "solve", "-n", "0", "--format", "json"};
    c.insert(c.end(), spec.args.begin(), spec.args.end());
    c.push_back(name);
    Run r = run(c, directory);
    nlohmann::json doc = nlohmann::json::parse(r.out, nullptr, false);
    if (r.status != 0 || doc.is_discarded()) {
      ++failures;
      std::cout << "FAIL: solve exited " << r.status << ":\n" << r.out << r.err;
    } else {
      std::string ours = solutionsOf(doc);
      compareSidecar(stem.string() + ".sol", ours, update, failures);
      if (argc == 4) checkWithClingo(argv[3], humanav, spec, name, directory, doc, ours, failures);
    }
  }
  // NAME.fixed: the program `humanav fix` writes; with humanav-expect, `verify` must call it correct.
  fs::path fixed = stem.string() + ".fixed";
  if (fs::exists(fixed)) {
    std::vector<std::string> c = {humanav.string(), "fix"};
    c.insert(c.end(), spec.fix_args.begin(), spec.fix_args.end());
    c.push_back(name);
    Run r = run(c, directory);
    if (r.status != 0 && r.status != 1) {
      ++failures;
      std::cout << "FAIL: fix exited " << r.status << ":\n" << r.err;
    } else {
      compareSidecar(fixed, r.out, update, failures);
    }
    if (!spec.expect.empty()) {
      std::vector<std::string> verify = {humanav.string(),          "verify",   "--constraints",
                                         fixed.filename().string(), "--expect", spec.expect};
      verify.insert(verify.end(), spec.verify_args.begin(), spec.verify_args.end());
      Run v = run(verify, directory);
      if (v.status != 0) {
        ++failures;
        std::cout << "FAIL: verify does not call " << fixed.filename().string() << " correct for " << spec.expect
                  << " (exit " << v.status << "):\n"
                  << v.out << v.err;
      }
    }
  } else if (!spec.expect.empty()) {
    ++failures;
    std::cout << "FAIL: humanav-expect without a " << fixed.filename().string() << " sidecar\n";
  }
  if (failures == 0) std::cout << "PASS: " << name << "\n";
  return failures == 0 ? 0 : 1;
}
