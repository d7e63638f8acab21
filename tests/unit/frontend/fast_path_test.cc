// The fast paths (simple ground facts; constraints and rules over plain atoms, comparisons and
// #count) must build exactly the IR that the ANTLR path builds: compared by ir::dumpStatement and
// node by node (ranges, features and their first uses included) on many generated inputs and on
// every statement of the corpora, and they must refuse every statement they cannot read in full.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "ParseTestSupport.h"
#include "frontend/FastPath.h"
#include "frontend/Scanner.h"
#include "frontend/StatementParser.h"

namespace humanav::frontend::testing {
namespace {

void expectSameRange(const SourceRange& a, const SourceRange& b, const std::string& what) {
  EXPECT_EQ(a.file, b.file) << what;
  EXPECT_EQ(a.begin, b.begin) << what;
  EXPECT_EQ(a.end, b.end) << what;
}

void expectSameTerm(const ir::Term& a, const ir::Term& b, const std::string& what) {
  EXPECT_EQ(a.kind, b.kind) << what;
  EXPECT_TRUE(a == b) << what;
  expectSameRange(a.range, b.range, what + " term " + ir::dumpTerm(a));
}

// Parses `text` (placed at `base` in a buffer) both ways and compares.
void compareBothPaths(const std::string& text, StatementParser& antlr) {
  SourceManager sources;
  std::string padding = "x.\n";  // the statement does not start at offset 0
  FileId file = sources.addBuffer("fast.lp", padding + text);
  auto base = static_cast<std::uint32_t>(padding.size());
  std::optional<ir::Statement> fast = parseSimpleFact(text, file, base);
  ASSERT_TRUE(fast.has_value()) << "the fast path should take: " << text;
  fast->range = SourceRange{file, base, base + static_cast<std::uint32_t>(text.size())};

  DiagnosticEngine engine(sources);
  bool non_ascii = std::any_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) >= 0x80; });
  ASSERT_TRUE(antlr.parse(text, file, base, non_ascii)) << text;
  BuiltStatement built = antlr.build(fast->range, engine);
  ASSERT_EQ(built.statements.size(), 1u) << text;
  const ir::Statement& slow = built.statements[0];
  EXPECT_TRUE(engine.pending().empty()) << text;

  EXPECT_EQ(ir::dumpStatement(*fast), ir::dumpStatement(slow)) << text;
  EXPECT_EQ(fast->kind, slow.kind);
  expectSameRange(fast->range, slow.range, text + " statement");
  EXPECT_TRUE(slow.features.empty() && fast->features.empty()) << text;
  const auto& fr = fast->as<ir::Rule>();
  const auto& sr = slow.as<ir::Rule>();
  EXPECT_EQ(fr.head.kind, sr.head.kind);
  EXPECT_TRUE(sr.body.empty());
  expectSameRange(fr.head.range, sr.head.range, text + " head");
  ASSERT_EQ(fr.head.disjuncts.size(), 1u);
  ASSERT_EQ(sr.head.disjuncts.size(), 1u);
  const auto& fl = fr.head.disjuncts[0];
  const auto& sl = sr.head.disjuncts[0];
  EXPECT_EQ(fl.kind, sl.kind);
  EXPECT_EQ(fl.sign, sl.sign);
  expectSameRange(fl.range, sl.range, text + " literal");
  expectSameRange(fl.atom.range, sl.atom.range, text + " atom");
  EXPECT_EQ(fl.atom.predicate, sl.atom.predicate);
  EXPECT_EQ(fl.atom.classical_negation, sl.atom.classical_negation);
  ASSERT_EQ(fl.atom.args.size(), sl.atom.args.size()) << text;
  for (std::size_t i = 0; i < fl.atom.args.size(); ++i) expectSameTerm(fl.atom.args[i], sl.atom.args[i], text);
}

TEST(FastPath, SameIrAsTheGrammarOnGeneratedFacts) {
  StatementParser antlr;
  std::mt19937 random(12345);
  const std::vector<std::string> names = {"edge", "p", "v", "is", "a_b", "node2", "cross_left", "xY_z9"};
  const std::vector<std::string> strings = {"\"n1\"",     "\"\"",     "\"a b\"",
                                            "\"Straße\"", "\"x,y)\"", "\"%not a comment\""};
  const std::vector<std::string> spaces = {"", " ", "  ", "\t", "\n"};
  auto pick = [&](const std::vector<std::string>& from) { return from[random() % from.size()]; };
  for (int round = 0; round < 600; ++round) {
    std::string text = pick(names);
    int arity = static_cast<int>(random() % 5);
    if (arity > 0) {
      text += pick(spaces) + "(";
      for (int i = 0; i < arity; ++i) {
        if (i) text += pick(spaces) + ",";
        text += pick(spaces);
        switch (random() % 3) {
          case 0: text += std::to_string(random() % 100000); break;
          case 1: text += pick(names); break;
          default: text += pick(strings); break;
        }
        text += pick(spaces);
      }
      text += ")";
    }
    text += pick(spaces) + ".";
    SCOPED_TRACE(text);
    compareBothPaths(text, antlr);
  }
  compareBothPaths("edge(123,456,\"n789\").", antlr);
  compareBothPaths("p(007).", antlr);
}

TEST(FastPath, LeavesEverythingElseToTheGrammar) {
  SourceManager sources;
  FileId file = sources.addBuffer("x.lp", "");
  for (const char* text :
       {"p(X).", "p(-1).", "p(0x1F).", "p(1..3).", "p(f(a)).", "not.", "p(not).", "p(\"a\\\"b\").", "p(a'). ", "_p(a).",
        "p(a) :- q.", "p(a); q.", "p(a) q.", "p(a)", "p(1;2).", "p(a,).", "p(99999999999999999999).",
        "p(1)\v."})  // clingo and the lexer: "lexer error" at the vertical tab
    EXPECT_FALSE(parseSimpleFact(text, file, 0).has_value()) << text;
}

// ---------------------------------------------------------------- rules and constraints

void expectSameTerms(const std::vector<ir::Term>& a, const std::vector<ir::Term>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    expectSameTerm(a[i], b[i], what);
    expectSameTerms(a[i].args, b[i].args, what + " argument");
  }
}

void expectSameAtom(const ir::Atom& a, const ir::Atom& b, const std::string& what) {
  EXPECT_EQ(a.predicate, b.predicate) << what;
  EXPECT_EQ(a.classical_negation, b.classical_negation) << what;
  expectSameRange(a.range, b.range, what + " atom");
  expectSameTerms(a.args, b.args, what + " atom arguments");
}

void expectSameGuard(const std::optional<ir::Guard>& a, const std::optional<ir::Guard>& b, const std::string& what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (!a) return;
  EXPECT_EQ(a->op, b->op) << what;
  expectSameTerm(a->term, b->term, what + " guard");
}

void expectSameLiteral(const ir::Literal& a, const ir::Literal& b, const std::string& what);

void expectSameLiterals(const std::vector<ir::Literal>& a, const std::vector<ir::Literal>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) expectSameLiteral(a[i], b[i], what + " literal " + std::to_string(i));
}

void expectSameLiteral(const ir::Literal& a, const ir::Literal& b, const std::string& what) {
  EXPECT_EQ(a.kind, b.kind) << what;
  EXPECT_EQ(a.sign, b.sign) << what;
  EXPECT_EQ(a.conditional, b.conditional) << what;
  EXPECT_EQ(a.boolean, b.boolean) << what;
  expectSameRange(a.range, b.range, what + " range");
  expectSameAtom(a.atom, b.atom, what);
  EXPECT_EQ(a.comparison.op, b.comparison.op) << what;
  expectSameTerm(a.comparison.lhs, b.comparison.lhs, what + " lhs");
  expectSameTerm(a.comparison.rhs, b.comparison.rhs, what + " rhs");
  EXPECT_EQ(a.builtin.kind, b.builtin.kind) << what;
  expectSameTerms(a.builtin.args, b.builtin.args, what + " builtin");
  EXPECT_EQ(a.aggregate.function, b.aggregate.function) << what;
  expectSameGuard(a.aggregate.left, b.aggregate.left, what + " left");
  expectSameGuard(a.aggregate.right, b.aggregate.right, what + " right");
  ASSERT_EQ(a.aggregate.elements.size(), b.aggregate.elements.size()) << what;
  for (std::size_t i = 0; i < a.aggregate.elements.size(); ++i) {
    const auto& ea = a.aggregate.elements[i];
    const auto& eb = b.aggregate.elements[i];
    expectSameRange(ea.range, eb.range, what + " element");
    expectSameTerms(ea.tuple, eb.tuple, what + " element tuple");
    expectSameLiterals(ea.condition, eb.condition, what + " element condition");
  }
  expectSameLiterals(a.condition, b.condition, what + " condition");
}

std::vector<std::string> featureList(const FeatureSet& set) {
  std::vector<std::string> out;
  set.forEach([&](Feature f) { out.emplace_back(featureId(f)); });
  return out;
}

// `slow` is what the grammar built for the statement whose fast result is `fast`.
void expectSameStatement(const FastStatement& fast, const BuiltStatement& slow_built, const std::string& text) {
  ASSERT_EQ(slow_built.statements.size(), 1u) << text;
  const ir::Statement& slow = slow_built.statements[0];
  const ir::Statement& quick = fast.statement;
  EXPECT_EQ(ir::dumpStatement(quick), ir::dumpStatement(slow)) << text;
  EXPECT_EQ(quick.kind, slow.kind) << text;
  expectSameRange(quick.range, slow.range, text + " statement");
  EXPECT_EQ(featureList(quick.features), featureList(slow.features)) << text;
  ASSERT_EQ(fast.uses.size(), slow_built.uses.size()) << text;
  for (std::size_t i = 0; i < fast.uses.size(); ++i) {
    EXPECT_EQ(featureId(fast.uses[i].feature), featureId(slow_built.uses[i].feature)) << text;
    expectSameRange(fast.uses[i].range, slow_built.uses[i].range, text + " feature use");
  }
  const auto& fr = quick.as<ir::Rule>();
  const auto& sr = slow.as<ir::Rule>();
  EXPECT_EQ(fr.head.kind, sr.head.kind) << text;
  expectSameRange(fr.head.range, sr.head.range, text + " head");
  expectSameLiterals(fr.head.disjuncts, sr.head.disjuncts, text + " head");
  EXPECT_TRUE(sr.head.choices.empty() && sr.head.head_aggregate_elements.empty()) << text;
  expectSameLiterals(fr.body, sr.body, text + " body");
}

// Parses `text` (placed after a first line in a buffer) both ways and compares.
void compareRule(const std::string& text, StatementParser& antlr) {
  SourceManager sources;
  std::string padding = "x.\n";
  FileId file = sources.addBuffer("fast.lp", padding + text);
  auto base = static_cast<std::uint32_t>(padding.size());
  std::optional<FastStatement> fast = parseSimpleRule(text, file, base);
  ASSERT_TRUE(fast.has_value()) << "the fast path should take: " << text;
  SourceRange range{file, base, base + static_cast<std::uint32_t>(text.size())};
  fast->statement.range = range;

  DiagnosticEngine engine(sources);
  antlr.setBufferEnd(static_cast<std::uint32_t>(padding.size() + text.size()));
  ASSERT_TRUE(antlr.parse(text, file, base, false)) << text;
  BuiltStatement built = antlr.build(range, engine);
  EXPECT_TRUE(engine.pending().empty()) << text;
  expectSameStatement(*fast, built, text);
}

// A random rule or constraint in the fast path's shapes, with random white space between tokens
// (runs of spaces stand for comments, which the scanner blanks before the parser sees them).
class RuleGenerator {
 public:
  explicit RuleGenerator(unsigned seed) : random_(seed) {}

  std::string rule() {
    std::string text;
    if (random_() % 3 == 0)
      text += atom(true) + space() + ":-";
    else
      text += ":-";
    int literals = 1 + static_cast<int>(random_() % 5);
    for (int i = 0; i < literals; ++i) {
      if (i) text += space() + ",";
      text += space();
      switch (random_() % 4) {
        case 0: text += atom(true); break;
        case 1: text += std::string("not") + (random_() % 2 ? " " : "\n") + space() + atom(true); break;
        case 2: text += operand() + space() + pick(operators_) + space() + operand(); break;
        default: text += count(); break;
      }
    }
    return text + space() + "." + space();
  }

 private:
  std::string pick(const std::vector<std::string>& from) { return from[random_() % from.size()]; }
  std::string space() { return pick(spaces_); }
  std::string variable() { return pick(variables_); }
  std::string simpleOperand() {
    return random_() % 3 == 0 ? std::to_string(random_() % (random_() % 2 ? 10 : 2147483648u)) : variable();
  }
  std::string operand() {
    if (random_() % 4) return simpleOperand();
    return simpleOperand() + space() + (random_() % 2 ? "+" : "-") + space() + simpleOperand();
  }
  // `arithmetic`: arguments may be `a + b` (not in an aggregate's condition, which the fast path
  // leaves to the grammar: TreeBuilder records its features after the guard's).
  std::string atom(bool arithmetic) {
    std::string text = pick(names_);
    int arity = static_cast<int>(random_() % 4);
    if (arity == 0) return text;
    text += space() + "(";
    for (int i = 0; i < arity; ++i) {
      if (i) text += space() + ",";
      text += space();
      text += random_() % 3 == 0 ? pick(names_) : arithmetic ? operand() : simpleOperand();
      text += space();
    }
    return text + ")";
  }
  std::string count() {
    std::string text = pick(functions_) + space() + "{" + space();
    int k = 1 + static_cast<int>(random_() % 3);
    for (int i = 0; i < k; ++i) text += (i ? space() + "," + space() : "") + variable();
    text += space() + ":" + space() + atom(false) + space() + "}" + space() + pick(operators_) + space();
    return text + std::to_string(random_() % 5);
  }
  const std::vector<std::string> functions_ = {"#count", "#count", "#sum", "#min", "#max"};

  std::mt19937 random_;
  const std::vector<std::string> names_ = {"p", "edge", "cross_left", "a_b", "node2", "xY_z9", "nota", "vv", "iss"};
  const std::vector<std::string> variables_ = {"X", "Y", "T", "Lane", "X_1", "Junction2", "Nota"};
  const std::vector<std::string> operators_ = {"<", "<=", ">", ">=", "=", "!="};
  const std::vector<std::string> spaces_ = {"", "", " ", "  ", "\t", "\n", "\r\n", "\f", "          "};
};

TEST(FastPath, SameIrAsTheGrammarOnGeneratedRules) {
  StatementParser antlr;
  RuleGenerator generator(20261224);
  for (int round = 0; round < 1500; ++round) {
    std::string text = generator.rule();
    SCOPED_TRACE(text);
    compareRule(text, antlr);
    if (::testing::Test::HasFatalFailure()) return;
  }
  for (const char* text : {":- p.",
                           ":- not p.",
                           ":- X < 3.",
                           "p(X) :- q(X), not r(X).",
                           ":- #count{X : p(X)} > 1.",
                           ":- #count{X,Y : p(X,Y)} != 2, q.",
                           ":- p(X), X != 2147483647.",
                           ":-p,q,r.",
                           "ok:-a.",
                           ":- p(007).",
                           ":- nota.",
                           ":- not nota.",
                           ":- X=Y.",
                           ":- 1 < 2.",
                           "p :- #count{ X : q(X) } >= 3.",
                           ":- Nota < Yv.",
                           "next(T0,T) :- stage(T0), step(T), T = T0 + 1.",
                           ":- p(X-1), X+1 != Y-2.",
                           ":- #sum{W,X : p(X,W)} > 3.",
                           ":- #min{X : p(X)} < 2.",
                           ":- #max{X : p(X)} <= 2.",
                           "p(X+1) :- q(X)."})
    compareRule(text, antlr);
}

// Mutants of generated rules (a character inserted, deleted or doubled, as a fuzzer would): whatever
// the fast path still takes, the grammar must read without a diagnostic into the same IR.
TEST(FastPath, SameIrAsTheGrammarOnMutatedRules) {
  StatementParser antlr;
  RuleGenerator generator(7);
  std::mt19937 random(99);
  const std::string alphabet = " \t\n\v(),.:;-!<=>#{}|\"'_%~@+*/\\aXz09";
  std::size_t taken = 0, refused = 0;
  for (int round = 0; round < 4000; ++round) {
    std::string text = generator.rule();
    std::size_t at = random() % text.size();
    switch (random() % 3) {
      case 0: text.insert(at, 1, alphabet[random() % alphabet.size()]); break;
      case 1: text.erase(at, 1); break;
      default: text.insert(at, text.substr(at, 1 + random() % 4)); break;
    }
    SourceManager sources;
    FileId file = sources.addBuffer("mutant.lp", text);
    if (!parseSimpleRule(text, file, 0)) {
      ++refused;
      continue;
    }
    ++taken;
    SCOPED_TRACE(text);
    compareRule(text, antlr);
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GT(taken, 500u);
  EXPECT_GT(refused, 500u);
}

TEST(FastPath, RuleFastPathLeavesEverythingElseToTheGrammar) {
  SourceManager sources;
  FileId file = sources.addBuffer("x.lp", "");
  for (const char* text : {"p.",        // a fact: parseSimpleFact's or the grammar's
                           "p(X).",     // a fact with a variable
                           ":- .",      // an empty body
                           ":- p; q.",  // ';' in a body (a dialect feature)
                           "a | b :- c.",
                           "a ; b :- c.",
                           "a v b :- c.",
                           "a, b :- c.",  // disjunctions
                           "{a} :- b.",
                           "1 {a; b} 2.",
                           "#count{X : p(X)} = 1 :- q.",  // choice and aggregate heads
                           ":- p(X*1).",
                           ":- X = Y+1+Z.",
                           ":- X < -1.",
                           ":- p(-1).",     // arithmetic, signs
                           ":- p(\"a\").",  // strings
                           ":- p(f(X)).",
                           ":- p(f (X)).",
                           ":- F(1) < 2.",
                           ":- p(F (1)).",  // function terms
                           ":- p(X) : q(X).",
                           ":- p(X) :.",  // conditional literals
                           ":- 1 < #count{X : p(X)}.",
                           ":- 1 < #count{X : p(X)} < 3.",  // left guards
                           ":- N = #count{X : p(X)}.",
                           ":- #count{X : p(X)} = N.",  // assignments
                           ":- #count{X : p(X)}.",
                           ":- #count{X : p(X)} 2.",  // no right operator
                           ":- #count{X : p(X); Y : q(Y)} > 1.",
                           ":- #count{X : p(X), q(X)} > 1.",  // several
                           ":- #count{X : not p(X)} > 1.",
                           ":- #count{a : p(a)} > 1.",
                           ":- #count{ : p} > 1.",
                           ":- #count{X :- p(X)} > 1.",
                           ":- #counter{X : p(X)} > 1.",
                           ":- #sum+{X : p(X)} > 1.",
                           ":- #times{X : p(X)} > 1.",
                           ":- #minimize{X : p(X)} > 1.",
                           ":- #maxint{X : p(X)} > 1.",
                           ":- #avg{X : p(X)} > 1.",
                           ":- #count{X+1 : p(X)} > 1.",
                           ":- #count{X : p(X)} > N+1.",
                           ":- #count{X : p(X+1)} != 1.",
                           ":- X + 1 + 2 < Y.",
                           ":- X * 2 < Y.",
                           ":- X / 2 < Y.",
                           ":- X \\ 2 < Y.",
                           ":- X ** 2 < Y.",
                           ":- p(a+1).",
                           ":- X + -1 < Y.",
                           ":- -X + 1 < Y.",
                           ":- X + a < Y.",
                           ":- X+ < Y.",
                           ":- p(X+).",
                           ":- X & 1 < Y.",
                           ":- X ? 1 < Y.",
                           ":- X ^ 1 < Y.",
                           ":- |X| < Y.",
                           ":- (X+1) < Y.",
                           ":- p(X+1..3).",  // arithmetic beyond one + or -
                           ":- not #count{X : p(X)} > 1.",
                           ":- #count[p(X)] > 1.",
                           ":- -p.",
                           ":- not -p.",
                           ":- not not p.",
                           ":- not X < 1.",  // classical and double negation
                           ":- X == Y.",
                           ":- X <> Y.",
                           ":- X =< Y.",
                           ":- X \\= Y.",
                           ":- X =:= Y.",
                           ":- X =\\= Y.",  // dialects
                           ":- X is Y.",
                           ":- p, !.",
                           ":- \\+ p.",  // Prolog
                           ":- a < b.",
                           ":- p < 1.",  // comparisons of constants (left to the grammar)
                           ":- _ < 1.",
                           ":- _X < 1.",
                           ":- p(_).",
                           ":- p(_X).",
                           ":- X' < 1.",
                           ":- p(a').",
                           ":- 'p.",
                           ":- p(X) ,.",
                           ":- p(),.",
                           ":- p().",
                           ":- p(X,).",
                           ":- p(0x1F).",
                           ":- X < 0x1F.",
                           ":- X < 1..3.",
                           ":- p(1..3).",
                           ":- X < 3a.",
                           ":- X < 99999999999999999999.",
                           ":- X < 2147483648.",
                           ":- v.",
                           ":- p(v).",
                           ":- is.",
                           ":- not.",
                           ":- p(not).",  // keywords of the lexer
                           ":- #true.",
                           ":- #false.",
                           ":- p, X.",
                           ":- X.",
                           ":- \"p\".",
                           ":~ p. [1@1]",
                           "p?",
                           "#show p/1.",
                           ":- p. q.",
                           ":- p.5",
                           ":- X < 3.5.",
                           ":- p(a)\v.",
                           ":- p\xC3\xA9.",
                           ":- p :- q.",
                           "p :- q :- r.",
                           "p(X) :- q(X)",
                           ":- p(X)"})
    EXPECT_FALSE(parseSimpleRule(text, file, 0).has_value()) << text;
}

// Every statement of every corpus file: wherever the fast paths take one, the grammar builds the
// same IR for it without a diagnostic.
std::string readWhole(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

TEST(FastPath, SameIrAsTheGrammarOnEveryCorpusStatement) {
  namespace fs = std::filesystem;
  std::vector<fs::path> roots = {fs::path(HUMANAV_SOURCE_DIR) / "examples",
                                 fs::path(HUMANAV_SOURCE_DIR) / "tests/golden", fs::path(HUMANAV_SOURCE_DIR) / "kb",
                                 fs::path(HUMANAV_SOURCE_DIR) / "frontend/fuzz/seeds",  // the fuzzer's seeds
                                 "/usr/share/doc/gringo/examples"};
  StatementParser antlr;
  std::size_t files = 0, statements = 0, rules_taken = 0, facts_taken = 0;
  for (const fs::path& root : roots) {
    if (!fs::is_directory(root)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (!entry.is_regular_file()) continue;
      std::string extension = entry.path().extension().string();
      if (extension != ".lp" && extension != ".dl") continue;
      ++files;
      SourceManager sources;
      std::string content = readWhole(entry.path());
      FileId file = sources.addBuffer(entry.path().string(), content);
      DiagnosticEngine scan_diagnostics(sources);
      if (!validateText(content, file, scan_diagnostics)) continue;  // the parser reads no statement of it
      StatementScanner scanner(sources.text(file), file, Dialect::Auto, scan_diagnostics, ScannerLimits{});
      antlr.setBufferEnd(static_cast<std::uint32_t>(content.size()));
      ScannedStatement scanned;
      while (scanner.next(scanned)) {
        if (scanned.kind != ScannedStatement::Kind::Statement) continue;
        ++statements;
        std::string where =
            entry.path().string() + " at byte " + std::to_string(scanned.begin) + ": " + std::string(scanned.text);
        SourceRange range{file, scanned.begin, scanned.end};
        if (auto fast = parseSimpleRule(scanned.text, file, scanned.begin)) {
          ++rules_taken;
          fast->statement.range = range;
          DiagnosticEngine engine(sources);
          ASSERT_TRUE(antlr.parse(scanned.text, file, scanned.begin, scanned.non_ascii)) << where;
          BuiltStatement built = antlr.build(range, engine);
          EXPECT_TRUE(engine.pending().empty()) << where;
          expectSameStatement(*fast, built, where);
        } else if (auto fact = parseSimpleFact(scanned.text, file, scanned.begin)) {
          ++facts_taken;
          fact->range = range;
          DiagnosticEngine engine(sources);
          ASSERT_TRUE(antlr.parse(scanned.text, file, scanned.begin, scanned.non_ascii)) << where;
          BuiltStatement built = antlr.build(range, engine);
          EXPECT_TRUE(engine.pending().empty()) << where;
          ASSERT_EQ(built.statements.size(), 1u) << where;
          EXPECT_EQ(ir::dumpStatement(*fact), ir::dumpStatement(built.statements[0])) << where;
          EXPECT_TRUE(built.uses.empty()) << where;
        }
        if (::testing::Test::HasFatalFailure()) return;
      }
    }
  }
  // The corpora hold hundreds of files; the paths must take a good share of their statements,
  // or this test compares nothing.
  EXPECT_GT(files, 100u);
  // (the repository's own files alone give 193 rules and 107 facts; gringo's examples add more).
  EXPECT_GT(rules_taken, 150u) << statements << " statements";
  EXPECT_GT(facts_taken, 80u) << statements << " statements";
  std::cout << files << " files, " << statements << " statements: " << rules_taken << " rules and " << facts_taken
            << " facts taken by the fast paths\n";
}

}  // namespace
}  // namespace humanav::frontend::testing
