// Where a planner run spends its time, call by call (`--stats`, like clingo's --stats): our own
// parsing and emitting, and every add (clingo's parse), ground and solve of the embedded solver.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace humanav::solver {

struct CallStat {
  std::string phase;  // "parse", "emit", "add", "ground", "solve"
  std::string what;   // e.g. the file parsed, the part grounded, the assumptions' count
  double seconds = 0;
  std::optional<std::size_t> models;         // solve: models enumerated
  std::optional<std::int64_t> ground_atoms;  // solve: clingo's problem.lp.atoms (the program so far)
  std::optional<std::int64_t> ground_rules;  // solve: clingo's problem.lp.rules
};

class Stats {
 public:
  void record(CallStat call) { calls_.push_back(std::move(call)); }
  const std::vector<CallStat>& calls() const { return calls_; }
  double total(const std::string& phase) const {
    double sum = 0;
    for (const auto& call : calls_)
      if (call.phase == phase) sum += call.seconds;
    return sum;
  }

 private:
  std::vector<CallStat> calls_;
};

// Records one call's duration into `stats` (if any) when it goes out of scope.
class ScopedStat {
 public:
  ScopedStat(Stats* stats, std::string phase, std::string what)
      : stats_(stats), start_(std::chrono::steady_clock::now()) {
    call_.phase = std::move(phase);
    call_.what = std::move(what);
  }
  ~ScopedStat() {
    if (!stats_) return;
    call_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    stats_->record(std::move(call_));
  }
  ScopedStat(const ScopedStat&) = delete;
  ScopedStat& operator=(const ScopedStat&) = delete;
  CallStat& call() { return call_; }

 private:
  Stats* stats_;
  std::chrono::steady_clock::time_point start_;
  CallStat call_;
};

}  // namespace humanav::solver
