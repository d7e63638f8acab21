// The one registry of checks (as clang-tidy's `registerCheck<X>("misc-unused-parameters")`): a
// check's name is its primary diagnostic id from ir/DiagnosticIds.def, given once, in Registry.cc.
#pragma once

#include <functional>
#include <initializer_list>
#include <memory>
#include <string_view>
#include <vector>

#include "passes/Pass.h"

namespace humanav::passes {

class CheckRegistry {
 public:
  struct Entry {
    DiagId id;                    // the name (diagInfo(id).id) and what --passes selects
    std::vector<DiagId> reports;  // id first, then any further ids the check reports
    std::function<std::unique_ptr<Pass>()> create;
    std::string_view name() const { return diagInfo(id).id; }
    std::string_view description() const { return diagInfo(id).summary; }
  };

  // Registers the check class T under its primary diagnostic id (and the further ids it reports).
  template <class T>
  void registerCheck(DiagId id, std::initializer_list<DiagId> also = {}) {
    std::vector<DiagId> reports{id};
    reports.insert(reports.end(), also.begin(), also.end());
    entries_.push_back(Entry{id, reports, [id, reports]() -> std::unique_ptr<Pass> {
                               std::unique_ptr<Pass> pass = std::make_unique<T>();
                               pass->id_ = id;
                               pass->reports_ = reports;
                               return pass;
                             }});
  }

  const std::vector<Entry>& entries() const { return entries_; }
  const Entry* find(std::string_view name) const;

 private:
  std::vector<Entry> entries_;
};

// Every check, in pipeline order (filled by Registry.cc).
const CheckRegistry& checkRegistry();

}  // namespace humanav::passes
