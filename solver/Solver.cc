// The clingo session: one libclingo Control per Solver, its configuration, grounding, solving and
// the translation of clingo's messages into our diagnostics. Over 600 lines because these share
// the Control's state; what does not (the input guard, the guard rewrite, the minimal conflict)
// lives in InputGuard.cc, GuardRewrite.cc and MinimalConflict.cc.
#include "solver/Solver.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <clingo.hh>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "solver/ClingoMessage.h"
#include "solver/GuardRewrite.h"
#include "solver/InputGuard.h"

namespace humanav::solver {
namespace {

using Clock = std::chrono::steady_clock;

// clingo stops (and throws) after this many messages; enough for any real program.
constexpr unsigned kMessageLimit = 200;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Interrupts synchronous solves at their deadlines: one thread per process that sleeps until the
// earliest deadline. A solve arms it (a lock and a notify) and disarms it (a lock): the solving
// thread never waits for the watchdog to be scheduled, which on a loaded machine is what a thread
// per solve, or clingo's asynchronous mode, costs at every hand-over. disarm() removes the entry
// under the lock that the watchdog interrupts under, so after it the control is never touched; an
// interrupt that lands after the search ended but before disarm() stops this solve's handle, which
// is still open (the caller reports the time limit: the deadline had passed).
class SolveWatchdog {
 public:
  // The process's watchdog. After fork() the child has no watchdog thread (and maybe a held lock):
  // it gets a new one; the parent's copy is left unused.
  static SolveWatchdog& instance() {
    static std::mutex creating;
    static SolveWatchdog* current = nullptr;
    static pid_t owner = 0;
    std::lock_guard<std::mutex> lock(creating);
    if (!current || owner != ::getpid()) {
      current = new SolveWatchdog();  // never deleted: its detached thread may outlive main()
      owner = ::getpid();
    }
    return *current;
  }

  std::uint64_t arm(clingo_control_t* control, Clock::time_point deadline) {
    std::uint64_t token = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!started_) {
        std::thread([this] { run(); }).detach();
        started_ = true;
      }
      token = next_token_++;
      entries_.push_back({token, control, deadline, false});
    }
    wake_.notify_one();
    return token;
  }
  // Whether the deadline of `token` fired.
  bool disarm(std::uint64_t token) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (it->token == token) {
        bool fired = it->fired;
        entries_.erase(it);
        return fired;
      }
    return false;
  }

 private:
  struct Entry {
    std::uint64_t token;
    clingo_control_t* control;
    Clock::time_point deadline;
    bool fired;
  };
  SolveWatchdog() = default;

  [[noreturn]] void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      const auto now = Clock::now();
      auto next = Clock::time_point::max();
      for (Entry& e : entries_) {
        if (e.fired) continue;
        if (e.deadline <= now) {
          e.fired = true;
          clingo_control_interrupt(e.control);
        } else {
          next = std::min(next, e.deadline);
        }
      }
      if (next == Clock::time_point::max())
        wake_.wait(lock);
      else
        wake_.wait_until(lock, next);
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Entry> entries_;  // one per solve in progress: a handful
  std::uint64_t next_token_ = 1;
  bool started_ = false;
};

// Arms the watchdog for one solve; disarmed when it goes out of scope, or by stop().
class SolveDeadline {
 public:
  SolveDeadline(clingo_control_t* control, Clock::time_point deadline)
      : token_(SolveWatchdog::instance().arm(control, deadline)) {}
  SolveDeadline(const SolveDeadline&) = delete;
  SolveDeadline& operator=(const SolveDeadline&) = delete;
  ~SolveDeadline() { stop(); }
  // Whether the deadline fired (only the first call can say so).
  bool stop() {
    if (token_ == 0) return false;
    const bool fired = SolveWatchdog::instance().disarm(token_);
    token_ = 0;
    return fired;
  }

 private:
  std::uint64_t token_;
};

std::uint32_t countLines(const std::string& text) {
  return 1 + static_cast<std::uint32_t>(std::count(text.begin(), text.end(), '\n'));
}

struct LoggedMessage {
  Clingo::WarningCode code;
  std::string text;
};

// "opt-mode=enum" is how we ask for every model with its costs; clingo notes that no bound was
// given, which says nothing about the user's program.
bool isOwnConfigurationNotice(const LoggedMessage& message) { return message.text.starts_with("opt-mode=enum"); }

// The live controls, for interruptSearch() from a signal handler: lock-free slots, and a count of
// handlers inside the loop so that a control is never destroyed under one.
constexpr std::size_t kControlSlots = 64;
std::atomic<clingo_control_t*> g_controls[kControlSlots];
std::atomic<int> g_interrupting{0};
std::atomic<bool> g_interrupt_requested{false};

void registerControl(clingo_control_t* control) {
  for (auto& slot : g_controls) {
    clingo_control_t* empty = nullptr;
    if (slot.compare_exchange_strong(empty, control)) return;
  }
  // More live solvers than slots: the extra ones still see g_interrupt_requested before solving.
}

void unregisterControl(clingo_control_t* control) {
  for (auto& slot : g_controls) {
    clingo_control_t* expected = control;
    if (slot.compare_exchange_strong(expected, nullptr)) break;
  }
  while (g_interrupting.load() > 0) {
  }
}

}  // namespace

void interruptSearch() noexcept {
  g_interrupt_requested.store(true);
  g_interrupting.fetch_add(1);
  for (auto& slot : g_controls)
    if (clingo_control_t* control = slot.load()) clingo_control_interrupt(control);
  g_interrupting.fetch_sub(1);
}

bool searchInterrupted() noexcept { return g_interrupt_requested.load(); }

struct Solver::Impl {
  // Every add() occupies its own range of line numbers: its text is preceded by as many newlines as
  // the earlier texts had lines, so that clingo's "<block>:LINE" (the same name for every add, and
  // also used by messages at grounding time) tells which text and which of its lines is meant.
  struct Block {
    std::uint32_t first_line = 1;
    std::uint32_t line_count = 0;
    std::optional<backend::SourceMap> map;
    std::string part;
  };

  Impl(DiagnosticEngine& engine, SolveOptions options)
      : diagnostics(engine), defaults(std::move(options)), control({}, logger(), kMessageLimit) {
    registerControl(control.to_c());
  }
  ~Impl() { unregisterControl(control.to_c()); }

  void log(Clingo::WarningCode code, char const* text) {
    std::lock_guard lock(messages_mutex);
    messages.push_back(LoggedMessage{code, text ? text : ""});
  }

  Clingo::Logger logger() {
    return [this](Clingo::WarningCode code, char const* text) { log(code, text); };
  }

  const Block* blockOfLine(std::uint32_t line) const {
    auto it = std::upper_bound(blocks.begin(), blocks.end(), line,
                               [](std::uint32_t l, const Block& block) { return l < block.first_line; });
    if (it == blocks.begin()) return nullptr;
    --it;
    if (line >= it->first_line + it->line_count) return nullptr;
    return &*it;
  }

  // The original range of a clingo location, or an invalid range plus words saying where in the
  // solver's input it is (for text added without a source map).
  std::pair<SourceRange, std::string> mapLocation(const ClingoLocation& location) const {
    const Block* block = blockOfLine(location.line);
    if (!block)
      return {SourceRange{},
              fmt::format("at line {}, column {} of the solver's input", location.line, location.column)};
    const std::uint32_t local_line = location.line - block->first_line + 1;
    if (block->map) {
      SourceRange range = block->map->lookup(local_line);
      if (range.valid()) return {range, {}};
    }
    return {SourceRange{}, fmt::format("at line {}, column {} of the clingo text of part '{}'", local_line,
                                       location.column, block->part)};
  }

  // Turns clingo's pending messages into diagnostics; returns how many were errors.
  std::size_t drainMessages() {
    std::vector<LoggedMessage> taken;
    {
      std::lock_guard lock(messages_mutex);
      taken.swap(messages);
    }
    std::size_t errors = 0;
    for (const LoggedMessage& logged : taken) {
      if (isOwnConfigurationNotice(logged)) continue;
      ClingoMessage message = parseClingoMessage(logged.text);
      const bool is_error = message.main.severity == "error" || logged.code == Clingo::WarningCode::RuntimeError;
      SourceRange range;
      std::string where;
      if (message.main.location) std::tie(range, where) = mapLocation(*message.main.location);
      Diagnostic& diagnostic =
          diagnostics.report(is_error ? DiagId::SolverError : DiagId::SolverWarning, range, message.main.text);
      if (!where.empty()) diagnostic.note("clingo reported this " + where);
      for (const ClingoMessagePart& note : message.notes) {
        SourceRange note_range;
        std::string note_where;
        if (note.location) std::tie(note_range, note_where) = mapLocation(*note.location);
        diagnostic.note(note_where.empty() ? note.text : note.text + " (" + note_where + ")", note_range);
      }
      if (is_error) ++errors;
    }
    return errors;
  }

  // Reports a failure that clingo signalled by an exception, unless its logger already explained it.
  void reportFailure(const std::exception& error, std::size_t logged_errors, SourceRange range = {}) {
    if (logged_errors == 0) diagnostics.report(DiagId::SolverError, range, error.what());
  }

  bool usable() {
    if (!unusable) return true;
    diagnostics.report(DiagId::SolverError, {},
                       "the solver cannot continue after clingo's earlier error; create a new solver");
    return false;
  }

  bool refuseUnsafeDirectives(const std::string& text, const backend::SourceMap* map) {
    return solver::refuseUnsafeDirectives(text, map, defaults.allow_scripts, diagnostics);
  }

  // Registers the next block and returns its text, preceded by the newlines that place it there.
  std::string placeBlock(const std::string& text, const backend::SourceMap* map, const std::string& part) {
    Block block;
    block.first_line = next_line;
    block.line_count = countLines(text);
    if (map) block.map = *map;
    block.part = part;
    next_line += block.line_count;
    std::string padded(block.first_line - 1, '\n');
    padded += text;
    blocks.push_back(std::move(block));
    return padded;
  }

  // Parses without side effects, so that a rejected text leaves the program untouched (clingo's own
  // add() would keep a parse error and refuse every later grounding). `parsed_again`: the caller
  // hands the same text to clingo, which repeats any warning, so a success reports nothing here.
  bool parses(const std::string& padded, const std::function<void(Clingo::AST::Statement&&)>& sink, bool parsed_again) {
    try {
      Clingo::parse_program(padded.c_str(), sink, logger(), kMessageLimit);
    } catch (const std::exception& error) {
      reportFailure(error, drainMessages());
      return false;
    }
    if (parsed_again) {
      std::lock_guard lock(messages_mutex);
      messages.clear();
      return true;
    }
    return drainMessages() == 0;
  }

  std::optional<Clingo::Symbol> readSymbol(const std::string& text, std::string_view what) {
    std::string detail;
    try {
      Clingo::Symbol symbol = Clingo::parse_term(
          text.c_str(), [&](Clingo::WarningCode, char const* message) { detail = message; }, kMessageLimit);
      return symbol;
    } catch (const std::exception& error) {
      if (detail.empty()) detail = error.what();
    }
    auto parsed = parseClingoMessage(detail);
    diagnostics.report(DiagId::SolverError, {}, fmt::format("cannot read {} '{}': {}", what, text, parsed.main.text));
    return std::nullopt;
  }

  // The symbol of an atom that the grounded program declares #external (others are diagnosed).
  std::optional<Clingo::Symbol> externalAtom(const std::string& text, std::string_view action) {
    auto symbol = readSymbol(text, "the external atom");
    if (!symbol) return std::nullopt;
    auto atoms = control.symbolic_atoms();
    auto it = atoms.find(*symbol);
    if (it == atoms.end() || !it->is_external()) {
      diagnostics.report(
          DiagId::SolverWarning, {},
          fmt::format("'{}' is not an external atom of the grounded program; {} it has no effect", text, action));
      return std::nullopt;
    }
    return symbol;
  }

  void configure(const SolveOptions& options) {
    auto solve = control.configuration()["solve"];
    std::string models = std::to_string(options.model_limit);
    switch (options.reasoning) {
      case Reasoning::Enumerate:
        solve["enum_mode"] = "auto";
        solve["opt_mode"] = "enum";  // every model, each with its costs
        break;
      case Reasoning::Optimal:
        solve["enum_mode"] = "auto";
        solve["opt_mode"] = "optN";  // find the optimum, then enumerate the optimal models
        break;
      case Reasoning::Brave:
      case Reasoning::Cautious:
        // Consequences of the optimal models when the program optimises (DLV's query semantics).
        solve["enum_mode"] = options.reasoning == Reasoning::Brave ? "brave" : "cautious";
        solve["opt_mode"] = "optN";
        models = "0";  // consequences need the whole search space
        break;
    }
    solve["models"] = models.c_str();
  }

  // Assumption texts to solver literals. An atom that does not exist is false: assuming it false is
  // a no-op, assuming it true makes the problem unsatisfiable (`impossible`).
  bool assumptionLiterals(const std::vector<std::string>& assumptions, std::vector<Clingo::literal_t>& literals,
                          bool& impossible) {
    impossible = false;
    auto atoms = control.symbolic_atoms();
    for (const std::string& assumption : assumptions) {
      std::string_view text = assumption;
      bool value = true;
      if (text.starts_with("not ")) {
        value = false;
        text.remove_prefix(4);
      } else if (text.starts_with("-")) {
        value = false;
        text.remove_prefix(1);
      }
      auto symbol = readSymbol(std::string(text), "the assumption");
      if (!symbol) return false;
      auto it = atoms.find(*symbol);
      if (it == atoms.end()) {
        if (value) impossible = true;
        continue;
      }
      literals.push_back(value ? it->literal() : -it->literal());
    }
    return true;
  }

  struct ModelCollector {
    const SolveOptions& options;
    SolveResult& result;
    const std::vector<Clingo::literal_t>& watched;  // the literals of result.watched_atoms
    std::size_t reported = 0;

    static ModelArg readArg(const Clingo::Symbol& symbol) {
      ModelArg arg;
      if (symbol.type() == Clingo::SymbolType::Number) {
        arg.kind = ModelArg::Kind::Number;
        arg.number = symbol.number();
      } else if (symbol.type() == Clingo::SymbolType::Function && !symbol.is_negative() && symbol.arguments().empty() &&
                 symbol.name()[0] != '\0') {
        arg.kind = ModelArg::Kind::Constant;
        arg.name = symbol.name();
      } else {
        arg.text = symbol.to_string();
      }
      return arg;
    }

    static ModelAtom atomOf(const Clingo::Symbol& symbol) {
      ModelAtom atom;
      if (symbol.type() != Clingo::SymbolType::Function) return atom;
      atom.name = symbol.name();
      atom.negative = symbol.is_negative();
      Clingo::SymbolSpan arguments = symbol.arguments();
      atom.args.reserve(arguments.size());
      for (const Clingo::Symbol& argument : arguments) atom.args.push_back(readArg(argument));
      return atom;
    }

    Model convert(const Clingo::Model& model, bool optimal) const {
      Model converted;
      const bool by_literal = options.symbol_atoms && !options.watched_signatures.empty();
      if (by_literal) {
        for (std::size_t i = 0; i < watched.size(); ++i)
          if (model.is_true(watched[i])) converted.watched.push_back(static_cast<std::uint32_t>(i));
      }
      if (options.text_atoms || (options.symbol_atoms && !by_literal)) {
        for (const Clingo::Symbol& symbol : model.symbols(Clingo::ShowType::Shown)) {
          if (options.text_atoms) converted.atoms.push_back(symbol.to_string());
          if (options.symbol_atoms && !by_literal) converted.symbols.push_back(atomOf(symbol));
        }
      }
      std::sort(converted.atoms.begin(), converted.atoms.end());
      converted.costs = model.cost();
      converted.optimal = optimal;
      return converted;
    }

    void take(const Clingo::Model& model) {
      ++reported;
      switch (options.reasoning) {
        case Reasoning::Enumerate: result.models.push_back(convert(model, false)); break;
        case Reasoning::Optimal: {
          // Without an optimisation statement every model is optimal (clasp then proves nothing).
          const bool optimal = model.optimality_proven() || model.cost().empty();
          if (optimal) result.models.push_back(convert(model, true));
          break;
        }
        case Reasoning::Brave:
        case Reasoning::Cautious:
          // Each consequence model refines the previous one; the last is the answer. Models of the
          // optimisation phase (stable models) are not consequences.
          if (model.type() != Clingo::ModelType::StableModel) {
            result.models.assign(1, convert(model, model.optimality_proven()));
          }
          break;
      }
    }
  };

  SolveResult solve(const SolveOptions& options, const std::vector<std::string>& assumptions) {
    const auto start = Clock::now();
    SolveResult result;
    result.status = SolveStatus::Error;
    if (!usable()) return result;

    std::vector<Clingo::literal_t> literals;
    bool impossible = false;
    if (!assumptionLiterals(assumptions, literals, impossible)) return result;
    if (g_interrupt_requested.load()) {
      result.status = SolveStatus::Unknown;
      result.interrupted = true;
      result.seconds = secondsSince(start);
      return result;
    }
    if (impossible) {
      result.status = SolveStatus::Unsatisfiable;
      result.exhausted = true;
      result.seconds = secondsSince(start);
      return result;
    }

    // The watched signatures' atoms and literals, once for this solve.
    std::vector<Clingo::literal_t> watched;
    if (options.symbol_atoms && !options.watched_signatures.empty()) {
      try {
        auto atoms = control.symbolic_atoms();
        for (const auto& [name, arity] : options.watched_signatures) {
          Clingo::Signature signature(name.c_str(), static_cast<std::uint32_t>(arity), true);
          for (auto it = atoms.begin(signature); it != atoms.end(); ++it) {
            result.watched_atoms.push_back(ModelCollector::atomOf(it->symbol()));
            watched.push_back(it->literal());
          }
        }
      } catch (const std::exception& error) {
        reportFailure(error, drainMessages());
        return result;
      }
    }
    ModelCollector collector{options, result, watched};
    bool timed_out = false;
    Clingo::SolveResult summary;
    try {
      configure(options);
      // The search runs in this thread, with or without a time limit: clingo's asynchronous mode
      // hands every model and the result over between two threads, and on a loaded machine each
      // hand-over waits for a CPU (hundreds of short solves per check). The limit is a watchdog that
      // interrupts this control at the deadline.
      std::optional<SolveDeadline> watchdog;
      if (options.time_limit_seconds > 0)
        watchdog.emplace(control.to_c(), start + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(options.time_limit_seconds)));
      auto handle = control.solve(Clingo::LiteralSpan{literals.data(), literals.size()}, nullptr, false, true);
      for (;;) {
        const Clingo::Model& model = handle.model();
        if (!model) break;
        collector.take(model);
        handle.resume();
      }
      if (watchdog) timed_out = watchdog->stop();
      summary = handle.get();
    } catch (const std::exception& error) {
      reportFailure(error, drainMessages());
      result.seconds = secondsSince(start);
      return result;
    }
    drainMessages();

    result.seconds = secondsSince(start);
    // A cancel at the time limit also counts as "interrupted" for clingo; only interruptSearch() is one here.
    result.interrupted = g_interrupt_requested.load();
    result.model_count = options.reasoning == Reasoning::Enumerate || options.reasoning == Reasoning::Optimal
                             ? result.models.size()
                             : collector.reported;
    if (timed_out && !result.interrupted) {
      result.status = SolveStatus::Unknown;
      result.exhausted = false;
      // Partial consequences are not consequences.
      if (options.reasoning == Reasoning::Brave || options.reasoning == Reasoning::Cautious) result.models.clear();
      diagnostics
          .report(DiagId::SolverTimeout, {},
                  fmt::format("the solver stopped at the time limit of {} s; the result is unknown",
                              options.time_limit_seconds))
          .note(fmt::format("{} model(s) had been found", result.models.size()));
      return result;
    }
    result.exhausted = summary.is_exhausted();
    if (summary.is_satisfiable()) {
      result.status = SolveStatus::Satisfiable;
    } else if (summary.is_unsatisfiable()) {
      result.status = SolveStatus::Unsatisfiable;
    } else {
      result.status = SolveStatus::Unknown;
    }
    if (options.reasoning == Reasoning::Optimal && !result.models.empty() && !result.models.front().costs.empty()) {
      result.optimum = result.models.front().costs;
    }
    return result;
  }

  DiagnosticEngine& diagnostics;
  SolveOptions defaults;
  std::mutex messages_mutex;
  std::vector<LoggedMessage> messages;
  std::vector<Block> blocks;
  std::uint32_t next_line = 1;
  bool unusable = false;
  Stats* stats = nullptr;
  Clingo::Control control;  // last: its logger refers to the members above
};

Solver::Solver(DiagnosticEngine& diagnostics, SolveOptions options)
    : impl_(std::make_unique<Impl>(diagnostics, std::move(options))) {}

Solver::~Solver() = default;

bool Solver::add(const std::string& text, const backend::SourceMap* map, const std::string& part,
                 const std::vector<std::string>& params) {
  return addText(text, map, part, params, /*check_first=*/true);
}

bool Solver::addEmitted(const std::string& text, const backend::SourceMap* map, const std::string& part,
                        const std::vector<std::string>& params) {
  return addText(text, map, part, params, /*check_first=*/false);
}

bool Solver::addText(const std::string& text, const backend::SourceMap* map, const std::string& part,
                     const std::vector<std::string>& params, bool check_first) {
  Impl& impl = *impl_;
  if (!impl.usable()) return false;
  ScopedStat stat(impl.stats, "add", fmt::format("part '{}', {} bytes", part, text.size()));
  if (!impl.refuseUnsafeDirectives(text, map)) return false;
  const std::string padded = impl.placeBlock(text, map, part);
  if (check_first && !impl.parses(
                         padded, [](Clingo::AST::Statement&&) {}, /*parsed_again=*/true))
    return false;
  std::vector<char const*> names;
  names.reserve(params.size());
  for (const std::string& param : params) names.push_back(param.c_str());
  try {
    impl.control.add(part.c_str(), Clingo::StringSpan{names.data(), names.size()}, padded.c_str());
  } catch (const std::exception& error) {
    impl.unusable = true;
    impl.reportFailure(error, impl.drainMessages());
    return false;
  }
  return impl.drainMessages() == 0;
}

bool Solver::addGuarded(const std::string& text, const std::string& guard) {
  namespace AST = Clingo::AST;
  Impl& impl = *impl_;
  if (!impl.usable()) return false;
  if (!impl.refuseUnsafeDirectives(text, nullptr)) return false;
  auto guard_symbol = impl.readSymbol(guard, "the guard atom");
  if (!guard_symbol) return false;
  if (guard_symbol->type() != Clingo::SymbolType::Function || guard_symbol->is_negative()) {
    impl.diagnostics.report(DiagId::SolverError, {}, fmt::format("the guard '{}' is not an atom", guard));
    return false;
  }

  std::vector<AST::Statement> statements;
  const std::string padded = impl.placeBlock(text, nullptr, "base");
  auto keep = [&](AST::Statement&& statement) { statements.push_back(std::move(statement)); };
  if (!impl.parses(padded, keep, /*parsed_again=*/false)) {
    return false;
  }

  addGuardLiteral(statements, *guard_symbol);
  try {
    impl.control.with_builder([&](Clingo::ProgramBuilder& builder) {
      for (const AST::Statement& statement : statements) builder.add(statement);
    });
  } catch (const std::exception& error) {
    impl.unusable = true;
    impl.reportFailure(error, impl.drainMessages());
    return false;
  }
  return impl.drainMessages() == 0;
}

bool Solver::ground(const std::vector<std::pair<std::string, std::vector<std::string>>>& parts) {
  Impl& impl = *impl_;
  if (!impl.usable()) return false;
  std::vector<std::vector<Clingo::Symbol>> arguments;
  arguments.reserve(parts.size());
  for (const auto& [name, params] : parts) {
    std::vector<Clingo::Symbol> symbols;
    for (const std::string& param : params) {
      auto symbol = impl.readSymbol(param, fmt::format("an argument of part '{}'", name));
      if (!symbol) return false;
      symbols.push_back(*symbol);
    }
    arguments.push_back(std::move(symbols));
  }
  std::string names;
  for (const auto& [name, params] : parts) names += (names.empty() ? "" : ", ") + name;
  ScopedStat stat(impl.stats, "ground", "parts " + names);
  std::vector<Clingo::Part> clingo_parts;
  clingo_parts.reserve(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    clingo_parts.emplace_back(parts[i].first.c_str(), Clingo::SymbolSpan{arguments[i].data(), arguments[i].size()});
  }
  try {
    impl.control.ground(Clingo::PartSpan{clingo_parts.data(), clingo_parts.size()});
  } catch (const std::exception& error) {
    impl.unusable = true;
    impl.reportFailure(error, impl.drainMessages());
    return false;
  }
  return impl.drainMessages() == 0;
}

bool Solver::assignExternal(const std::string& atom, std::optional<bool> value) {
  Impl& impl = *impl_;
  if (!impl.usable()) return false;
  auto symbol = impl.externalAtom(atom, "assigning");
  if (!symbol) return false;
  const Clingo::TruthValue truth =
      !value ? Clingo::TruthValue::Free : (*value ? Clingo::TruthValue::True : Clingo::TruthValue::False);
  try {
    impl.control.assign_external(*symbol, truth);
  } catch (const std::exception& error) {
    impl.reportFailure(error, impl.drainMessages());
    return false;
  }
  return impl.drainMessages() == 0;
}

bool Solver::releaseExternal(const std::string& atom) {
  Impl& impl = *impl_;
  if (!impl.usable()) return false;
  auto symbol = impl.externalAtom(atom, "releasing");
  if (!symbol) return false;
  try {
    impl.control.release_external(*symbol);
  } catch (const std::exception& error) {
    impl.reportFailure(error, impl.drainMessages());
    return false;
  }
  return impl.drainMessages() == 0;
}

SolveResult Solver::solve(const std::vector<std::string>& assumptions) { return solve(impl_->defaults, assumptions); }

SolveResult Solver::solve(const SolveOptions& options, const std::vector<std::string>& assumptions) {
  Impl& impl = *impl_;
  if (!impl.stats) return impl.solve(options, assumptions);
  ScopedStat stat(impl.stats, "solve",
                  fmt::format("{} assumption(s), model limit {}", assumptions.size(), options.model_limit));
  SolveResult result = impl.solve(options, assumptions);
  stat.call().models = result.model_count;
  try {
    auto lp = impl.control.statistics()["problem"]["lp"];
    stat.call().ground_atoms = static_cast<std::int64_t>(lp["atoms"].value());
    stat.call().ground_rules = static_cast<std::int64_t>(lp["rules"].value());
  } catch (const std::exception&) {
    // clingo keeps no program statistics for this solve; the times stand alone
  }
  return result;
}

void Solver::setStats(Stats* stats) { impl_->stats = stats; }

SolveResult solveText(const std::string& text, const backend::SourceMap* map, DiagnosticEngine& diagnostics,
                      const SolveOptions& options) {
  Solver solver(diagnostics, options);
  SolveResult failed;
  failed.status = SolveStatus::Error;
  if (!solver.add(text, map)) return failed;
  if (!solver.ground()) return failed;
  return solver.solve(options);
}

}  // namespace humanav::solver
