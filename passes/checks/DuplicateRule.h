// [duplicate-rule]: a statement equal to an earlier one up to the names of its variables and the
// order of its body literals (and of its head's disjuncts): it adds nothing. Facts are compared by
// their text (one 16-byte entry per fact, so a million facts stay cheap); rules, constraints and
// weak constraints by a canonical form. Statements in different #program parts are never
// duplicates. Streams; reports in finish().
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "passes/Pass.h"

namespace humanav::passes {

class DuplicateRuleCheck : public Pass {
 public:
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;
  void finish(PassContext& context) override;

 private:
  struct Fact {
    std::uint64_t hash;
    std::uint32_t begin;
    std::uint32_t end;
  };
  struct FileRun {
    std::size_t first;  // index of the first fact of this file in facts_
    FileId file;
  };
  void report(SourceRange duplicate, SourceRange original, PassContext& context);

  std::vector<Fact> facts_;
  // A file of a million equal facts must not make a million diagnostics (they would not fit in
  // memory under the bad-input tests' 2 GiB): the first kMaxReports are reported, the rest counted.
  static constexpr std::size_t kMaxReports = 200;
  std::size_t reported_ = 0;
  std::size_t unreported_ = 0;
  SourceRange last_unreported_;
  std::vector<FileRun> files_;
  std::unordered_map<std::string, SourceRange> rules_;
  std::uint64_t part_ = 0;  // a hash of the current #program part
  SourceRange last_fact_;   // a pool `p(1;2).` becomes several facts with one range
};

}  // namespace humanav::passes
