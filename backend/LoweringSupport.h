// The helpers the lowerings share (internal to backend/): IR builders, DLV's built-ins, weak
// constraints and queries. Defined in Lowering.cc.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "backend/EmitContext.h"

namespace humanav::backend::detail {

using namespace ir;

inline constexpr std::size_t kMaxPoolExpansion = 4096;     // rules one statement may expand into
inline constexpr std::int64_t kMaxExplicitRange = 100000;  // ASP-Core-2 has no intervals: facts are listed
Literal comparisonLiteral(CompareOp op, Term lhs, Term rhs, SourceRange range = {});
Literal atomLiteral(const std::string& predicate, std::vector<Term> args, SourceRange range = {},
                    NafSign sign = NafSign::None);
inline Term intTerm(std::int64_t v) { return Term::integer(v); }
inline Term varTerm(Symbol s) { return Term::variable(s); }
inline bool isSimpleVariable(const Term& t) { return t.kind == TermKind::Variable; }
Statement ruleStatement(Rule rule, const Statement& like);
Statement factStatement(const std::string& predicate, std::vector<Term> args, SourceRange range);
// `#show name/arity.`, where a leading '-' in `name` (as the name table keeps it) is classical negation.
Statement signatureShow(const std::string& name, std::size_t arity);
// `#succ(X,Y)` and friends are relations over 0..#maxint; clingo's infix arithmetic is unbounded,
// so each argument gets an interval guard that binds it (and bounds it) exactly as DLV does.
std::vector<Literal> lowerBuiltin(const Literal& l, EmitContext& context, const Term& maxint);
// Replaces built-ins by arithmetic everywhere in a literal list (bodies and conditions).
std::vector<Literal> lowerBuiltins(const std::vector<Literal>& literals, EmitContext& context, const Term& maxint);
// Anonymous variables in positive atoms of a DLV weak constraint multiply its ground instances;
// they get names so that the tuple can keep those instances apart.
void nameAnonymous(Term& t, VariableNames& vars);
// DLV `[W:L]` counts every violated ground instance; clingo counts distinct tuples. The tuple is
// therefore the body's global variables, plus a tag when several weak constraints could collide.
Statement weakFromDlv(const Statement& s, EmitContext& context, const Term& maxint, std::optional<std::int64_t> tag);
std::size_t countDlvWeak(const Program& program);
// A DLV query `p(X)?` becomes output of exactly the matching atoms; the solver then computes
// brave or cautious consequences (EmitResult::has_query).
Statement showForQuery(const Statement& s, EmitResult& result);

}  // namespace humanav::backend::detail
