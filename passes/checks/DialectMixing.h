// [dialect-mixing]: constructs of a dialect other than the target.
//  - With --to D: every construct D cannot read is an error at its first use in each statement,
//    with a fix-it in D's syntax where one keeps the meaning (`v` -> `;`/`|`, `[W:L]` -> `[W@L,vars]`,
//    `#maxint`/`#int` -> a constant and a range, `#succ` / `+(X,Y,Z)` -> arithmetic, `==` -> `=`).
//  - Without --to, under --from auto: a program no single dialect reads (it mixes, say, DLV's `v`
//    with clingo's choice rules) is a warning at each construct the best-fitting dialect lacks,
//    with a note at the first construct of each dialect; and `%* ... *%`, which clingo reads as a
//    block comment and DLV as a line comment, in a program otherwise read as DLV or DLV2.
// With an explicit --from, the frontend's [dialect-feature] already reports what it cannot read.
// Streams (keeps the first uses of the features that matter); reports in finish().
#pragma once

#include <map>
#include <string>
#include <vector>

#include "passes/Pass.h"

namespace humanav::passes {

class DialectMixingCheck : public Pass {
 public:
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;
  void finish(PassContext& context) override;

  struct Use {
    SourceRange range;
    std::map<int, std::string> fixes;  // replacement per target family (backend's Clingo=0, Dlv=1, Core2=2)
  };

 private:
  void reportForTarget(Feature feature, const Use& use, Dialect target, PassContext& context);
  void dropIntFixWithoutBound(Use& use, const PassContext& context) const;

  std::map<Feature, std::vector<Use>> uses_;  // without --to: every use (capped) of each feature
  std::vector<SourceRange> block_comments_;
  std::vector<Use> pending_int_;  // with --to: the uses of #int, reported in finish()
  bool bound_declared_ = false;   // `#maxint = N.` or `#const maxint = N.` somewhere in the program
  FeatureSet features_;
};

}  // namespace humanav::passes
