// Analyses computed once per run and shared by the checks that read them (MLIR's getAnalysis<T>(),
// Souffle's tu.getAnalysis<A>()). An analysis sees every statement as it streams past (observe)
// and is complete after finish(); a check asks for it in Pass::initialize() and reads it in
// Pass::finish():
//
//   void initialize(PassContext& c) override { c.analyses.require<DefUseIndex>(); }
//   void finish(PassContext& c) override { const DefUseIndex& uses = c.analyses.get<DefUseIndex>(); ... }
//
// An analysis is a class with a default constructor, `void observe(const ir::Statement&)` and
// `void finish()`, deriving from Analysis. The ones in passes/analyses/: SignatureTable,
// DefUseIndex, DependencyGraph.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <utility>
#include <vector>

#include "ir/Ir.h"

namespace humanav::passes {

class Analysis {
 public:
  virtual ~Analysis() = default;
  virtual void observe(const ir::Statement& statement) = 0;
  virtual void finish() {}
};

class AnalysisManager {
 public:
  // Before the first statement: makes sure T is computed over the whole stream.
  template <class T>
  T& require() {
    if (T* found = find<T>()) return *found;
    if (started_) throw std::logic_error("analysis required after the first statement");
    auto owned = std::make_unique<T>();
    T& ref = *owned;
    analyses_.emplace_back(std::type_index(typeid(T)), std::move(owned));
    return ref;
  }
  // After finish(): the analysis, complete. Asking for one nobody required is a programming error.
  template <class T>
  const T& get() const {
    const T* found = const_cast<AnalysisManager*>(this)->find<T>();
    if (!found || !finished_) throw std::logic_error("analysis read without require<T>() before the stream");
    return *found;
  }

  void observe(const ir::Statement& statement) {
    started_ = true;
    for (auto& [type, analysis] : analyses_) analysis->observe(statement);
  }
  void finish() {
    for (auto& [type, analysis] : analyses_) analysis->finish();
    finished_ = true;
  }
  bool empty() const { return analyses_.empty(); }

 private:
  template <class T>
  T* find() {
    for (auto& [type, analysis] : analyses_)
      if (type == std::type_index(typeid(T))) return static_cast<T*>(analysis.get());
    return nullptr;
  }

  std::vector<std::pair<std::type_index, std::unique_ptr<Analysis>>> analyses_;
  bool started_ = false;
  bool finished_ = false;
};

}  // namespace humanav::passes
