// The typed program IR: what every dialect's text becomes, and what every emitter prints from.
// Nodes are plain values (copyable, movable); names are interned Symbols; every node has a range
// into the SourceManager and records the dialect features it used.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ir/Dialect.h"
#include "ir/Source.h"
#include "ir/Symbol.h"

namespace humanav::ir {

// ---------------------------------------------------------------- terms

enum class TermKind : std::uint8_t {
  Integer,    // value
  String,     // name = contents without quotes, escapes resolved
  Constant,   // name (a lowercase symbol, e.g. `a`)
  Variable,   // name
  Anonymous,  // `_`
  Function,   // name(args...); name may be empty for a tuple, see Tuple
  Tuple,      // (args...)
  Unary,      // unary_op args[0]
  Binary,     // args[0] binary_op args[1]
  Interval,   // args[0] .. args[1]
  Pool,       // args[0] ; args[1] ; ...  (an argument position with alternatives)
  External,   // @name(args...)
  Supremum,   // #sup
  Infimum,    // #inf
  MaxInt,     // DLV #maxint, or the constant it was bound to
};

enum class UnaryOp : std::uint8_t { Minus, Absolute, BitNot };
enum class BinaryOp : std::uint8_t { Add, Sub, Mul, Div, Mod, Pow, BitAnd, BitOr, BitXor };

struct Term {
  TermKind kind = TermKind::Integer;
  UnaryOp unary_op = UnaryOp::Minus;
  BinaryOp binary_op = BinaryOp::Add;
  std::int64_t value = 0;
  Symbol name;
  std::vector<Term> args;
  SourceRange range;

  static Term integer(std::int64_t v, SourceRange r = {});
  static Term constant(Symbol s, SourceRange r = {});
  static Term variable(Symbol s, SourceRange r = {});
  static Term string(Symbol s, SourceRange r = {});
  static Term function(Symbol s, std::vector<Term> args, SourceRange r = {});
  static Term binary(BinaryOp op, Term lhs, Term rhs, SourceRange r = {});
  static Term unary(UnaryOp op, Term t, SourceRange r = {});
  static Term interval(Term lo, Term hi, SourceRange r = {});
  static Term anonymous(SourceRange r = {});

  bool isGround() const;  // no variables (anonymous counts as a variable)
};

bool operator==(const Term& a, const Term& b);  // structural, ignores ranges

// ---------------------------------------------------------------- literals

enum class CompareOp : std::uint8_t { Eq, Ne, Lt, Le, Gt, Ge };
CompareOp flip(CompareOp op);    // a < b  <=>  b > a
CompareOp negate(CompareOp op);  // not (a < b) <=> a >= b

// p(t1,...,tn) or -p(t1,...,tn). Arity 0 has no args.
struct Atom {
  Symbol predicate;
  bool classical_negation = false;
  std::vector<Term> args;
  SourceRange range;
  std::size_t arity() const { return args.size(); }
};

struct Comparison {
  CompareOp op = CompareOp::Eq;
  Term lhs;
  Term rhs;
};

// DLV built-in predicates, kept as written so DLV output can print them back.
enum class BuiltinKind : std::uint8_t {
  Int,      // #int(X)
  Succ,     // #succ(X,Y): Y = X+1
  Prec,     // #prec(X,Y): Y = X-1
  Mod,      // #mod(X,Y,Z): Z = X mod Y
  Absdiff,  // #absdiff(X,Y,Z): Z = |X-Y|
  Rand,     // #rand(X,Y,Z)
  Plus,     // +(X,Y,Z): Z = X+Y
  Times,    // *(X,Y,Z): Z = X*Y
};
struct Builtin {
  BuiltinKind kind = BuiltinKind::Int;
  std::vector<Term> args;
};

struct Guard {
  CompareOp op = CompareOp::Eq;
  Term term;
};

enum class AggregateFunction : std::uint8_t { Count, Sum, SumPlus, Min, Max, Times };

struct Literal;

// `t1,...,tn : l1,...,lm` in an aggregate, #minimize or weak-constraint-like element.
struct AggregateElement {
  std::vector<Term> tuple;
  std::vector<Literal> condition;
  SourceRange range;
};

// [left op] #f{ elements } [op right]; `left` is written before the aggregate (`1 < #count{...}`),
// with its operator as written (so `1 < #count` has left = {Lt, 1}).
struct Aggregate {
  AggregateFunction function = AggregateFunction::Count;
  std::vector<AggregateElement> elements;
  std::optional<Guard> left;
  std::optional<Guard> right;
};

enum class NafSign : std::uint8_t { None, Not, NotNot };
enum class LiteralKind : std::uint8_t { Atom, Comparison, Builtin, Aggregate, Boolean };

struct Literal {
  NafSign sign = NafSign::None;
  LiteralKind kind = LiteralKind::Atom;
  Atom atom;              // kind Atom
  Comparison comparison;  // kind Comparison
  Builtin builtin;        // kind Builtin
  Aggregate aggregate;    // kind Aggregate
  bool boolean = true;    // kind Boolean (#true / #false)
  // A conditional literal `l : c1, ..., cn` (clingo). `conditional` with an empty condition is `l :`.
  bool conditional = false;
  std::vector<Literal> condition;
  SourceRange range;

  static Literal ofAtom(Atom a, NafSign sign = NafSign::None);
  static Literal ofComparison(Comparison c);
};

// ---------------------------------------------------------------- heads

enum class HeadKind : std::uint8_t {
  None,         // integrity constraint ":- body."
  Disjunction,  // one or more literals (a normal rule has exactly one), each may be conditional
  Choice,       // [lo op] { elements } [op hi]
  Aggregate,    // clingo head aggregate #count{ t : a : c } op u
};

struct ChoiceElement {
  Atom atom;  // unused when `comparison` is set
  std::vector<Literal> condition;
  SourceRange range;
  // clingo: an element that is a comparison (`{X=1; Y<2} = 1`). It counts as one true element
  // when it holds (and its condition does); it derives nothing.
  std::optional<Comparison> comparison;
};

struct HeadAggregateElement {
  std::vector<Term> tuple;
  Literal literal;  // the atom it may derive
  std::vector<Literal> condition;
  SourceRange range;
};

struct Head {
  HeadKind kind = HeadKind::None;
  std::vector<Literal> disjuncts;                             // Disjunction
  std::vector<ChoiceElement> choices;                         // Choice
  std::vector<HeadAggregateElement> head_aggregate_elements;  // Aggregate
  AggregateFunction function = AggregateFunction::Count;      // Aggregate
  std::optional<Guard> left;                                  // Choice / Aggregate
  std::optional<Guard> right;                                 // Choice / Aggregate
  SourceRange range;
};

// ---------------------------------------------------------------- statements

struct Rule {
  Head head;
  std::vector<Literal> body;
  bool isFact() const { return head.kind == HeadKind::Disjunction && head.disjuncts.size() == 1 && body.empty(); }
};

// `:~ body. [weight@level, terms]` (clingo/ASP-Core-2) or `:~ body. [weight:level]` (DLV).
struct WeakConstraint {
  std::vector<Literal> body;
  Term weight;                // defaults to 1 when omitted
  std::optional<Term> level;  // nullopt = default level
  std::vector<Term> terms;    // the tuple; empty for DLV
  bool dlv_style = false;     // written as [W:L]
};

// #minimize{ w@l,t : body ; ... }. / #maximize
struct Optimize {
  bool maximize = false;
  struct Element {
    Term weight;
    std::optional<Term> level;
    std::vector<Term> terms;
    std::vector<Literal> condition;
    SourceRange range;
  };
  std::vector<Element> elements;
};

// DLV query `p(X)?` (brave or cautious reasoning is chosen on the command line).
struct Query {
  Atom atom;
};

enum class ShowKind : std::uint8_t { All /* #show. */, Signature /* #show p/n. */, Term /* #show t : B. */ };
struct Show {
  ShowKind kind = ShowKind::All;
  Symbol predicate;
  std::size_t arity = 0;
  bool classical_negation = false;
  Term term;
  std::vector<Literal> body;
};

enum class ConstModifier : std::uint8_t { None, Default, Override };
struct Const {
  Symbol name;
  Term value;
  ConstModifier modifier = ConstModifier::None;
};

struct MaxIntDecl {  // DLV `#maxint = N.`
  std::int64_t value = 0;
};

struct Include {
  std::string path;
  bool system = false;  // #include <incmode>.
};

struct ProgramPart {  // #program base(a, b).
  Symbol name;
  std::vector<Symbol> params;
};

struct ExternalDecl {  // #external a : body. [value]
  Atom atom;
  std::vector<Literal> body;
  std::optional<Term> value;
};

struct HeuristicDecl {  // #heuristic a : body. [w@p, modifier]
  Atom atom;
  std::vector<Literal> body;
  Term weight;
  std::optional<Term> priority;
  Term modifier;
};

struct SignatureDecl {  // #defined p/n.  #project p/n.
  Symbol predicate;
  std::size_t arity = 0;
  bool classical_negation = false;
};

struct ProjectAtom {  // #project a : body.
  Atom atom;
  std::vector<Literal> body;
};

struct EdgeDecl {  // #edge (u,v) ; (x,y) : body.
  std::vector<std::pair<Term, Term>> edges;
  std::vector<Literal> body;
};

struct Script {  // #script (python) ... #end.  Kept verbatim, never executed unless allowed.
  Symbol language;
  std::string code;
};

using StatementData =
    std::variant<Rule, WeakConstraint, Optimize, Query, Show, Const, MaxIntDecl, Include, ProgramPart, ExternalDecl,
                 HeuristicDecl, SignatureDecl /* defined */, ProjectAtom, EdgeDecl, Script>;

enum class StatementKind : std::uint8_t {
  Rule,
  WeakConstraint,
  Optimize,
  Query,
  Show,
  Const,
  MaxInt,
  Include,
  Program,
  External,
  Heuristic,
  Defined,
  ProjectSignature,
  ProjectAtom,
  Edge,
  Script,
};
std::string_view statementKindName(StatementKind kind);

// Where a statement first used a dialect feature (for [dialect-feature], [dialect-mixing]).
struct FeatureUse {
  Feature feature;
  SourceRange range;
};

struct Statement {
  StatementKind kind = StatementKind::Rule;
  StatementData data;
  SourceRange range;
  FeatureSet features;
  std::vector<FeatureUse> feature_uses;  // the first use of each feature in `features`, in source order
  std::vector<std::string> comments;     // the `%` comment lines directly above, without the `%`
  // The `%` comments after code inside the statement and after its end on its last line, without
  // the `%`: printed after the statement, on its line.
  std::vector<std::string> trailing_comments;

  template <class T>
  T& as() {
    return std::get<T>(data);
  }
  template <class T>
  const T& as() const {
    return std::get<T>(data);
  }
  Origin origin(const SourceManager& sources) const { return sources.buffer(range.file).origin; }
};

struct Program {
  std::vector<Statement> statements;
  Dialect dialect = Dialect::Auto;        // the dialect it was read as
  FeatureSet features;                    // union over statements
  std::vector<std::string> end_comments;  // the `%` comment lines after the last statement, without the `%`
};

// ---------------------------------------------------------------- utilities

// Calls f(const Atom&, bool positive) for every atom occurrence in a statement (heads, bodies,
// aggregate and choice elements, conditions).
void forEachAtom(const Statement& statement, const std::function<void(const Atom&, bool in_head, bool positive)>& f);
// Calls f(const Term&) for every outermost term of a statement: atom and builtin arguments,
// comparison sides, aggregate tuples and guards, choice bounds, weights, levels and tuples of weak
// constraints and #minimize, #show terms, #const values, and the terms of the other directives.
// Subterms are not visited separately: walk `args` for them.
void forEachTerm(const Statement& statement, const std::function<void(const Term&)>& f);
// Calls f(const Term&) for every variable occurrence below `term`.
void forEachVariable(const Term& term, const std::function<void(const Term&)>& f);

}  // namespace humanav::ir
