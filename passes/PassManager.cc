#include "passes/PassManager.h"

#include <algorithm>
#include <chrono>

#include "ir/Verifier.h"
#include "passes/Registry.h"

namespace humanav::passes {

namespace {
bool listed(const std::vector<std::string>& list, std::string_view name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

// A check is worth running unless --no-warn silences every id it reports (errors cannot be silenced).
bool silenced(const CheckRegistry::Entry& entry, const DiagnosticOptions* options) {
  if (!options) return false;
  for (DiagId id : entry.reports) {
    const DiagInfo& info = diagInfo(id);
    if (info.default_severity >= Severity::Error) return false;
    if (!listed(options->disable, info.id) || listed(options->enable, info.id)) return false;
  }
  return true;
}
}  // namespace

std::optional<PassManager> PassManager::create(const PassManagerOptions& options, std::vector<std::string>* unknown) {
  const CheckRegistry& registry = checkRegistry();
  bool none = options.only.size() == 1 && options.only[0] == "none";
  bool ok = true;
  for (const auto* list : {&options.only, &options.disabled})
    for (const std::string& name : *list)
      if (!registry.find(name) && !(none && list == &options.only)) {
        ok = false;
        if (unknown) unknown->push_back(name);
      }
  if (!ok) return std::nullopt;
  PassManager manager;
  manager.time_ = options.time_passes;
  manager.verify_after_each_ = options.verify_after_each;
  manager.timings_.push_back({"(analyses)", 0});
  if (none) return manager;
  for (const CheckRegistry::Entry& entry : registry.entries()) {
    std::string name(entry.name());
    bool selected = options.only.empty() || listed(options.only, name);
    if (!selected || listed(options.disabled, name)) continue;
    // Explicitly selected checks run even when silenced: the user asked for them.
    if (options.only.empty() && silenced(entry, options.diagnostics)) continue;
    manager.passes_.push_back(entry.create());
    manager.timings_.push_back({name, 0});
  }
  return manager;
}

template <class F>
void PassManager::timed(std::size_t slot, F&& f) {
  if (!time_) {
    f();
    return;
  }
  auto start = std::chrono::steady_clock::now();
  f();
  timings_[slot].seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool PassManager::needsProgram() const {
  return std::any_of(passes_.begin(), passes_.end(), [](const auto& p) { return p->needsProgram(); });
}

void PassManager::initialize(PassContext& context) {
  for (std::size_t i = 0; i < passes_.size(); ++i) timed(i + 1, [&] { passes_[i]->initialize(context); });
}

void PassManager::runOnStatement(const ir::Statement& statement, PassContext& context) {
  if (!context.analyses.empty()) timed(0, [&] { context.analyses.observe(statement); });
  for (std::size_t i = 0; i < passes_.size(); ++i)
    timed(i + 1, [&] { passes_[i]->runOnStatement(statement, context); });
}

void PassManager::finish(PassContext& context) {
  timed(0, [&] { context.analyses.finish(); });
  for (std::size_t i = 0; i < passes_.size(); ++i) timed(i + 1, [&] { passes_[i]->finish(context); });
}

std::vector<std::string> PassManager::runOnProgram(ir::Program& program, PassContext& context) {
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < passes_.size(); ++i) {
    if (!passes_[i]->needsProgram()) continue;
    timed(i + 1, [&] { passes_[i]->runOnProgram(program, context); });
    if (verify_after_each_)
      for (std::string& p : ir::verifyProgram(program, context.sources))
        problems.push_back("after " + std::string(passes_[i]->name()) + ": " + p);
  }
  return problems;
}

std::vector<std::string> PassManager::run(ir::Program& program, PassContext& context) {
  initialize(context);
  for (const ir::Statement& s : program.statements) runOnStatement(s, context);
  finish(context);
  return runOnProgram(program, context);
}

std::vector<std::string_view> PassManager::names() const {
  std::vector<std::string_view> out;
  for (const auto& p : passes_) out.push_back(p->name());
  return out;
}

}  // namespace humanav::passes
