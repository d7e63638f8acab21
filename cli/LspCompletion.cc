// `humanav lsp`: completion: knowledge-base predicates, directives, and the values of an argument.
#include "cli/LspServerImpl.h"

namespace humanav::cli::lsp {

// Knowledge-base predicates as snippets with their sorts, and the directives of the dialect.
Json Server::completion(const Json& params) {
  Document& doc = document(params);
  LineIndex index(doc.text);
  std::size_t offset = params.contains("position") ? index.offset(params["position"]) : doc.text.size();
  if (auto values = argumentCompletion(doc, offset)) return {{"isIncomplete", false}, {"items", *values}};
  // Typing '(' or ',' outside such an argument asks for nothing.
  if (params.contains("context") && params["context"].is_object() && params["context"].contains("triggerCharacter") &&
      params["context"]["triggerCharacter"] != "#")
    return {{"isIncomplete", false}, {"items", Json::array()}};
  Json items = Json::array();
  for (const auto& signature : kb::Schema::builtin().signatures()) {
    if (signature.role == ir::PredicateRole::Internal) continue;
    std::string name(signature.name.str());
    std::string snippet = name;
    if (!signature.arguments.empty()) {
      snippet += "(";
      for (std::size_t i = 0; i < signature.arguments.size(); ++i) {
        std::string sort(ir::sortName(signature.arguments[i]));
        snippet += (i ? ", " : "") + std::string("${") + std::to_string(i + 1) + ":" + sort + "}";
      }
      snippet += ")";
    }
    items.push_back({{"label", name},
                     {"kind", 3},  // Function
                     {"detail", signature.typed()},
                     {"documentation", std::string(ir::predicateRoleName(signature.role)) + ": " + signature.doc},
                     {"insertText", snippet},
                     {"insertTextFormat", 2}});
  }
  static const std::vector<std::string> kClingo = {"#show",    "#const",   "#external",  "#minimize", "#maximize",
                                                   "#count",   "#sum",     "#min",       "#max",      "#program",
                                                   "#defined", "#include", "#heuristic", "#project"};
  static const std::vector<std::string> kDlv = {"#maxint", "#int", "#succ",  "#prec", "#count",   "#sum",
                                                "#min",    "#max", "#times", "#mod",  "#absdiff", "#rand"};
  static const std::vector<std::string> kCore2 = {"#count", "#sum", "#min", "#max", "#show", "#const"};
  const auto& directives = doc.dialect == Dialect::Dlv ? kDlv : doc.dialect == Dialect::Clingo ? kClingo : kCore2;
  for (const auto& directive : directives)
    items.push_back(
        {{"label", directive}, {"kind", 14}, {"detail", std::string(dialectName(doc.dialect)) + " directive"}});
  return {{"isIncomplete", false}, {"items", items}};
}

// The atom whose argument list holds `offset`: its name and the 0-based argument.
std::optional<std::pair<std::string, std::size_t>> Server::enclosingArgument(const std::string& text,
                                                                             std::size_t offset) {
  constexpr std::size_t kLookBack = 2000;
  int depth = 0;
  std::size_t argument = 0;
  offset = std::min(offset, text.size());
  for (std::size_t i = offset; i-- > 0 && offset - i < kLookBack;) {
    char c = text[i];
    if (c == ')') {
      ++depth;
    } else if (c == '(') {
      if (depth > 0) {
        --depth;
        continue;
      }
      std::size_t end = i;
      while (i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_')) --i;
      if (i == end || !std::islower(static_cast<unsigned char>(text[i]))) return std::nullopt;
      return std::make_pair(text.substr(i, end - i), argument);
    } else if (c == ',' && depth == 0) {
      ++argument;
    } else {
      // The end of the statement before ('.' but not '..'), a string or a comment: no atom.
      bool period = c == '.' && (i + 1 >= text.size() || text[i + 1] != '.') && (i == 0 || text[i - 1] != '.');
      if (period || c == '"' || c == '%') return std::nullopt;
    }
  }
  return std::nullopt;
}

// Inside a KB atom's argument: the values of its sort (landmark names from the scenario, the
// constants of an enumerated sort). nullopt: not inside one.
std::optional<Json> Server::argumentCompletion(const Document& doc, std::size_t offset) {
  auto argument = enclosingArgument(doc.text, offset);
  if (!argument) return std::nullopt;
  std::optional<ir::Sort> sort;
  for (const ir::PredicateSignature* signature : kb::Schema::builtin().lookupName(argument->first))
    if (argument->second < signature->arguments.size()) {
      sort = signature->arguments[argument->second];
      break;
    }
  if (!sort) return std::nullopt;
  Json items = Json::array();
  if (*sort == ir::Sort::Landmark) {
    for (const auto& landmark : landmarks_)
      items.push_back({{"label", landmark}, {"kind", 21}, {"detail", "landmark of the scenario"}});
  } else {
    for (std::string_view constant : ir::sortConstants(*sort))
      items.push_back({{"label", std::string(constant)},
                       {"kind", 21},
                       {"detail", std::string(ir::sortName(*sort)) + ": " + std::string(ir::sortDescription(*sort))}});
  }
  if (items.empty()) return std::nullopt;
  return items;
}

}  // namespace humanav::cli::lsp
