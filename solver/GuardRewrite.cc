#include "solver/GuardRewrite.h"

namespace humanav::solver {

void addGuardLiteral(std::vector<Clingo::AST::Statement>& statements, const Clingo::Symbol& guard) {
  namespace AST = Clingo::AST;
  auto guardLiteral = [&](const Clingo::Location& location) {
    std::vector<AST::Term> arguments;
    for (const Clingo::Symbol& argument : guard.arguments()) arguments.push_back(AST::Term{location, argument});
    AST::Term atom{location, AST::Function{Clingo::add_string(guard.name()), std::move(arguments), false}};
    return AST::BodyLiteral{location, AST::Sign::None, AST::Literal{location, AST::Sign::None, std::move(atom)}};
  };
  for (AST::Statement& statement : statements) {
    auto& data = statement.data;
    std::vector<AST::BodyLiteral>* body = nullptr;
    if (data.is<AST::Rule>())
      body = &data.get<AST::Rule>().body;
    else if (data.is<AST::Minimize>())
      body = &data.get<AST::Minimize>().body;
    else if (data.is<AST::External>())
      body = &data.get<AST::External>().body;
    else if (data.is<AST::ShowTerm>())
      body = &data.get<AST::ShowTerm>().body;
    else if (data.is<AST::Heuristic>())
      body = &data.get<AST::Heuristic>().body;
    else if (data.is<AST::Edge>())
      body = &data.get<AST::Edge>().body;
    else if (data.is<AST::ProjectAtom>())
      body = &data.get<AST::ProjectAtom>().body;
    if (body) body->push_back(guardLiteral(statement.location));
  }
}

}  // namespace humanav::solver
