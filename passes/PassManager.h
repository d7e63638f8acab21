// Runs the selected checks over a stream of statements (PassManager::run*), feeding the shared
// analyses first, timing each check when asked (--time-passes) and, in tests, verifying the IR.
//
//   auto manager = PassManager::create(options, &unknown);       // --passes, --disable-pass
//   manager->initialize(context);                                 // checks require their analyses
//   for each statement: manager->runOnStatement(statement, context);
//   manager->finish(context);                                     // program-level checks report
//   if (manager->needsProgram()) manager->runOnProgram(program, context);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "passes/Pass.h"

namespace humanav::passes {

struct PassManagerOptions {
  std::vector<std::string> only;      // --passes=a,b (empty = all registered; "none" = no check)
  std::vector<std::string> disabled;  // --disable-pass=a
  bool time_passes = false;           // --time-passes: measure every check (costs two clock reads per call)
  bool verify_after_each = false;     // run ir::verifyProgram after every runOnProgram (tests turn this on)
  const DiagnosticOptions* diagnostics = nullptr;  // skip a check whose every id --no-warn silences
};

struct PassTiming {
  std::string name;
  double seconds = 0;
};

class PassManager {
 public:
  // Unknown check names are returned through `unknown` so the driver can report a usage error.
  static std::optional<PassManager> create(const PassManagerOptions& options,
                                           std::vector<std::string>* unknown = nullptr);

  bool empty() const { return passes_.empty(); }
  // Whether a selected check needs the whole program kept (the caller then calls runOnProgram).
  bool needsProgram() const;
  void initialize(PassContext& context);
  void runOnStatement(const ir::Statement& statement, PassContext& context);
  void finish(PassContext& context);
  // Returns the IR verifier's complaints (with the check after which they appeared) when
  // verify_after_each is set.
  std::vector<std::string> runOnProgram(ir::Program& program, PassContext& context);

  // All of the above over a program in memory (tests, fix, gate): initialize, every statement,
  // finish, runOnProgram. Returns what runOnProgram returns.
  std::vector<std::string> run(ir::Program& program, PassContext& context);

  // Per check, summed over all calls (zero unless time_passes); "(analyses)" first.
  const std::vector<PassTiming>& timings() const { return timings_; }
  std::vector<std::string_view> names() const;

 private:
  template <class F>
  void timed(std::size_t slot, F&& f);

  std::vector<std::unique_ptr<Pass>> passes_;
  std::vector<PassTiming> timings_;  // [0] = the analyses, [i+1] = passes_[i]
  bool time_ = false;
  bool verify_after_each_ = false;
};

}  // namespace humanav::passes
