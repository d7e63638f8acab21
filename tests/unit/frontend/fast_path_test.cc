// The fast path for simple ground facts must build exactly the IR that the ANTLR path builds:
// compared by ir::dumpStatement and node by node (ranges included) on many generated inputs.
#include <random>

#include "ParseTestSupport.h"
#include "frontend/FastPath.h"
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
        "p(a) :- q.", "p(a); q.", "p(a) q.", "p(a)", "p(1;2).", "p(a,).", "p(99999999999999999999)."})
    EXPECT_FALSE(parseSimpleFact(text, file, 0).has_value()) << text;
}

}  // namespace
}  // namespace humanav::frontend::testing
