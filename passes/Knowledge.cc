#include "passes/Knowledge.h"

#include <algorithm>

#include "ir/Visitor.h"

namespace humanav::passes {

Knowledge Knowledge::builtin() {
  Knowledge k;
  k.schema = &kb::Schema::builtin();
  k.name = "the built-in knowledge base";
  return k;
}

Knowledge Knowledge::fromProgram(const ir::Program& program, std::string name) {
  Knowledge k;
  k.schema = &kb::Schema::builtin();
  k.name = std::move(name);
  ir::visit(program, [&](const ir::Atom& a) {
    if (!a.classical_negation) k.mentioned.emplace(Signature{a.predicate, a.arity()}, a.range);
  });
  return k;
}

const ir::PredicateSignature* Knowledge::signature(Symbol name, std::size_t arity) const {
  if (!schema) return nullptr;
  const ir::PredicateSignature* s = schema->lookup(name.str(), arity);
  // A KB file that does not mention a schema predicate does not have it.
  if (s && !mentioned.empty() && !mentioned.count({name, arity})) return nullptr;
  return s;
}

bool Knowledge::knows(Symbol name, std::size_t arity) const {
  if (!mentioned.empty()) return mentioned.count({name, arity}) != 0;
  return schema && schema->lookup(name.str(), arity);
}

std::vector<std::size_t> Knowledge::aritiesOf(Symbol name) const {
  std::vector<std::size_t> out;
  if (!mentioned.empty()) {
    for (const auto& [sig, range] : mentioned)
      if (sig.first == name) out.push_back(sig.second);
  } else if (schema) {
    for (const auto* s : schema->lookupName(name.str())) out.push_back(s->arity());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace humanav::passes
