// What the checks know about the knowledge base when `--kb builtin|FILE` is given: its predicates
// (the schema's sorts and roles) and, for a KB file, every predicate the file mentions. Without
// --kb, PassContext::knowledge is null and the checks stay a general ASP linter.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>

#include "ir/Ir.h"
#include "kb/Schema.h"

namespace humanav::passes {

using Signature = std::pair<Symbol, std::size_t>;  // predicate name and arity

struct Knowledge {
  const kb::Schema* schema = nullptr;  // sorts and roles of the KB predicates (kb/schema.def)
  std::string name;                    // "kb/handbook.dl" or the --kb file, for messages
  // Predicates a --kb FILE mentions beyond the schema (heads and bodies), with their first mention.
  std::map<Signature, SourceRange> mentioned;

  // The built-in handbook: its schema is the whole interface (tests/unit/kb/schema_test.cc keeps
  // the schema and the handbook in step).
  static Knowledge builtin();
  // A knowledge base read from a file: the built-in schema's sorts where names and arities agree,
  // plus every predicate the file's statements mention.
  static Knowledge fromProgram(const ir::Program& program, std::string name);

  // The KB predicate name/arity (schema first), or nullptr.
  const ir::PredicateSignature* signature(Symbol name, std::size_t arity) const;
  // Whether the knowledge base derives or reads the predicate (so that it counts as defined and used).
  bool knows(Symbol name, std::size_t arity) const;
  // Every arity under which the knowledge base knows `name`.
  std::vector<std::size_t> aritiesOf(Symbol name) const;
};

}  // namespace humanav::passes
