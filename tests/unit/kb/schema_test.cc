// The schema (kb/schema.def) and the handbook agree: every predicate the handbook uses is declared
// with its arity, every declared predicate is used, and every constant in the handbook fits the
// sort the schema gives its argument.
#include "kb/Schema.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <set>

#include "frontend/Parser.h"
#include "ir/Sort.h"
#include "ir/Verifier.h"
#include "kb/KnowledgeBase.h"

namespace humanav::kb {
namespace {

struct ParsedHandbook {
  SourceManager sources;
  std::unique_ptr<DiagnosticEngine> diagnostics;
  CollectingDiagnosticConsumer collected;
  std::optional<ir::Program> program;
};

std::unique_ptr<ParsedHandbook> parseHandbook() {
  auto parsed = std::make_unique<ParsedHandbook>();
  parsed->diagnostics = std::make_unique<DiagnosticEngine>(parsed->sources);
  parsed->diagnostics->addConsumer(&parsed->collected);
  parsed->program = loadHandbook(parsed->sources, *parsed->diagnostics);
  parsed->diagnostics->flush();
  return parsed;
}

std::string describe(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += std::string(diagInfo(d.diag).id) + ": " + d.message + "\n";
  return out;
}

TEST(Schema, HandbookParsesAsDlvWithoutDiagnostics) {
  auto parsed = parseHandbook();
  ASSERT_TRUE(parsed->program.has_value()) << describe(parsed->collected.diagnostics);
  EXPECT_TRUE(parsed->collected.diagnostics.empty()) << describe(parsed->collected.diagnostics);
  EXPECT_GT(parsed->program->statements.size(), 60u);
  for (const ir::Statement& statement : parsed->program->statements)
    EXPECT_EQ(statement.origin(parsed->sources), Origin::KnowledgeBase);
  std::vector<std::string> problems = ir::verifyProgram(*parsed->program, parsed->sources);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(Schema, EveryHandbookPredicateIsDeclaredAndViceVersa) {
  auto parsed = parseHandbook();
  ASSERT_TRUE(parsed->program.has_value()) << describe(parsed->collected.diagnostics);
  std::set<std::pair<std::string, std::size_t>> used;
  for (const ir::Statement& statement : parsed->program->statements)
    ir::forEachAtom(statement, [&](const ir::Atom& atom, bool, bool) {
      used.emplace(std::string(atom.predicate.str()), atom.arity());
    });
  const Schema& schema = Schema::builtin();
  for (const auto& [name, arity] : used)
    EXPECT_NE(schema.lookup(name, arity), nullptr)
        << name << "/" << arity << " is used in the handbook but not in kb/schema.def";
  for (const ir::PredicateSignature& signature : schema.signatures())
    EXPECT_TRUE(used.count({std::string(signature.name.str()), signature.arity()}))
        << signature.display() << " is declared in kb/schema.def but the handbook never uses it";
}

TEST(Schema, HandbookConstantsFitTheirSorts) {
  auto parsed = parseHandbook();
  ASSERT_TRUE(parsed->program.has_value());
  const Schema& schema = Schema::builtin();
  std::size_t checked = 0;
  for (const ir::Statement& statement : parsed->program->statements)
    ir::forEachAtom(statement, [&](const ir::Atom& atom, bool, bool) {
      const ir::PredicateSignature* signature = schema.lookup(atom.predicate.str(), atom.arity());
      if (!signature) return;
      for (std::size_t i = 0; i < atom.args.size(); ++i) {
        if (!atom.args[i].isGround()) continue;
        ++checked;
        EXPECT_TRUE(ir::sortAdmits(signature->arguments[i], atom.args[i]))
            << signature->typed() << " argument " << i + 1 << " has a value outside its sort";
      }
    });
  EXPECT_GT(checked, 50u);
}

TEST(Schema, LooksUpByNameAndArity) {
  const Schema& schema = Schema::builtin();
  const ir::PredicateSignature* take_exit = schema.lookup("take_exit", 2);
  ASSERT_NE(take_exit, nullptr);
  EXPECT_EQ(take_exit->typed(), "take_exit(step, exit)");
  EXPECT_EQ(take_exit->role, ir::PredicateRole::Output);
  EXPECT_FALSE(take_exit->doc.empty());
  EXPECT_EQ(schema.lookup("take_exit", 1), nullptr);
  EXPECT_EQ(schema.lookup("turn_left", 1), nullptr);
  ASSERT_EQ(schema.lookupName("cross_left").size(), 1u);
  EXPECT_EQ(schema.lookup("sensed", 2)->role, ir::PredicateRole::Input);
  EXPECT_EQ(schema.lookup("coord_succ", 2)->role, ir::PredicateRole::Internal);
}

TEST(Schema, DefinedDirectivesForInputs) {
  std::string defined = Schema::builtin().definedDirectives();
  EXPECT_NE(defined.find("#defined sensed/2.\n"), std::string::npos);
  EXPECT_NE(defined.find("#defined closed_exit/2.\n"), std::string::npos);
  EXPECT_EQ(defined.find("cross_left"), std::string::npos);
}

TEST(Schema, SuggestsTheClosestPredicate) {
  const Schema& schema = Schema::builtin();
  ASSERT_NE(schema.closest("sensd"), nullptr);
  EXPECT_EQ(schema.closest("sensd")->display(), "sensed/2");
  ASSERT_NE(schema.closest("cross_lft"), nullptr);
  EXPECT_EQ(schema.closest("cross_lft")->display(), "cross_left/1");
  EXPECT_EQ(schema.closest("completely_unrelated_name"), nullptr);
}

TEST(Schema, DocumentedInTheInterfacePage) {
  // docs/kb-interface.md is the contract other layers code against: inputs and outputs must be in it.
  std::ifstream in(std::string(HUMANAV_SOURCE_DIR) + "/docs/kb-interface.md");
  ASSERT_TRUE(in) << "docs/kb-interface.md is missing";
  std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const ir::PredicateSignature& signature : Schema::builtin().signatures()) {
    std::string name(signature.name.str());
    bool mentioned =
        page.find("`" + name + "(") != std::string::npos || page.find("`" + name + "/") != std::string::npos;
    EXPECT_TRUE(mentioned) << signature.display() << " is not mentioned in docs/kb-interface.md";
  }
}

TEST(Sort, AdmitsValuesOfItsKind) {
  using ir::Sort;
  using ir::Term;
  EXPECT_TRUE(ir::sortAdmits(Sort::JunctionKind, Term::constant(Symbol::intern("roundabout"))));
  EXPECT_FALSE(ir::sortAdmits(Sort::JunctionKind, Term::constant(Symbol::intern("bridge"))));
  EXPECT_FALSE(ir::sortAdmits(Sort::Direction, Term::integer(2)));
  EXPECT_TRUE(ir::sortAdmits(Sort::Exit, Term::integer(4)));
  EXPECT_FALSE(ir::sortAdmits(Sort::Exit, Term::integer(5)));
  EXPECT_FALSE(ir::sortAdmits(Sort::Step, Term::integer(0)));
  EXPECT_TRUE(ir::sortAdmits(Sort::Step, Term::integer(9)));
  EXPECT_FALSE(ir::sortAdmits(Sort::Step, Term::integer(9), 3));
  EXPECT_TRUE(ir::sortAdmits(Sort::Stage, Term::integer(0), 3));
  EXPECT_TRUE(ir::sortAdmits(Sort::Landmark, Term::constant(Symbol::intern("bus_stop"))));
  // An interval stands for its values (`step(1..2)`): both ends are checked, an empty one admits.
  EXPECT_TRUE(ir::sortAdmits(Sort::Step, Term::interval(Term::integer(1), Term::integer(2))));
  EXPECT_FALSE(ir::sortAdmits(Sort::Step, Term::interval(Term::integer(0), Term::integer(2))));
  EXPECT_FALSE(ir::sortAdmits(Sort::Exit, Term::interval(Term::integer(3), Term::integer(5))));
  EXPECT_TRUE(ir::sortAdmits(Sort::Exit, Term::interval(Term::integer(5), Term::integer(1))));
  EXPECT_TRUE(ir::sortAdmits(Sort::Direction, Term::variable(Symbol::intern("D"))));
  EXPECT_EQ(ir::parseSort("junction_kind"), Sort::JunctionKind);
  EXPECT_EQ(ir::parseSort("nope"), std::nullopt);
  for (std::size_t i = 0; i < static_cast<std::size_t>(Sort::Count); ++i)
    EXPECT_EQ(ir::parseSort(ir::sortName(static_cast<Sort>(i))), static_cast<Sort>(i));
}

}  // namespace
}  // namespace humanav::kb
