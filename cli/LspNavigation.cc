// `humanav lsp`: hover, definition, references and document symbols, in the document and in the
// handbook (cli/LspHandbook.h).
#include "cli/LspServerImpl.h"

namespace humanav::cli::lsp {

const AtomUse* Server::atomAt(const Document& doc, std::size_t offset) {
  for (const auto& atom : doc.atoms)
    if (offset >= atom.begin && offset < std::max(atom.end, atom.begin + atom.name.size())) return &atom;
  return nullptr;
}

const VariableUse* Server::variableAt(const Document& doc, std::size_t offset) {
  for (const auto& v : doc.variables)
    if (offset >= v.begin && offset < std::max(v.end, v.begin + 1)) return &v;
  return nullptr;
}

std::string Server::wordAt(const Document& doc, std::size_t offset) {
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; };
  std::size_t begin = offset, end = offset;
  while (begin > 0 && word(doc.text[begin - 1])) --begin;
  while (end < doc.text.size() && word(doc.text[end])) ++end;
  return doc.text.substr(begin, end - begin);
}

std::string Server::pageOf(const std::string& id) {
  if (options_.docs_root.empty()) return "docs/diagnostics/" + id + ".md";
  return "[docs/diagnostics/" + id + ".md](" + pathToUri(options_.docs_root + "/" + id + ".md") + ")";
}

Json Server::hover(const Json& params) {
  Document& doc = document(params);
  LineIndex index(doc.text);
  std::size_t offset = index.offset(member(params, "position"));
  std::vector<std::string> parts;
  if (const VariableUse* variable = variableAt(doc, offset)) {
    std::string text = "variable `" + variable->name + "`";
    std::vector<std::string> binders;
    for (const auto& v : doc.variables)
      if (v.statement == variable->statement && v.name == variable->name && v.binds) {
        std::string atom = oneLine(std::string_view(doc.text).substr(v.atom_begin, v.atom_end - v.atom_begin), 60);
        std::string where =
            "`" + atom + "` (line " + std::to_string(index.position(v.atom_begin)["line"].get<std::size_t>() + 1) + ")";
        if (std::find(binders.begin(), binders.end(), where) == binders.end()) binders.push_back(where);
      }
    if (binders.empty()) {
      text += ": no positive body atom of this statement binds it (only a comparison such as `" + variable->name +
              " = ...` can; otherwise it is unsafe)";
    } else {
      text += ": bound by ";
      for (std::size_t i = 0; i < binders.size(); ++i) text += (i ? ", " : "") + binders[i];
    }
    parts.push_back(text);
  } else if (const AtomUse* atom = atomAt(doc, offset)) {
    const kb::Schema& schema = kb::Schema::builtin();
    const ir::PredicateSignature* signature = schema.lookup(atom->name, atom->arity);
    if (signature) {
      std::string text = "```\n" + signature->typed() + "\n```\n" +
                         std::string(ir::predicateRoleName(signature->role)) +
                         " predicate of the knowledge base: " + signature->doc;
      for (std::size_t i = 0; i < signature->arguments.size(); ++i)
        text += "\n- argument " + std::to_string(i + 1) + ": " + std::string(ir::sortName(signature->arguments[i])) +
                " (" + std::string(ir::sortDescription(signature->arguments[i])) + ")";
      if (const lsp::HandbookIndex* handbook = handbookFor(doc)) {
        std::string rules = handbookRules(*handbook, atom->name, atom->arity);
        if (!rules.empty())
          text += "\n\n" + rules;
        else if (signature->role == ir::PredicateRole::Input)
          text += "\n\nno rule of " + handbook->displayName() + " defines it: the scenario (perception) reports it";
      }
      parts.push_back(text);
    } else {
      std::string text = "`" + atom->name + "/" + std::to_string(atom->arity) + "`";
      auto others = schema.lookupName(atom->name);
      if (!others.empty()) text += ": the knowledge base has " + others.front()->display() + ", not this arity";
      std::vector<std::size_t> lines;
      for (const auto& use : doc.atoms)
        if (use.in_head && use.name == atom->name && use.arity == atom->arity)
          lines.push_back(static_cast<std::size_t>(index.position(use.begin)["line"].get<std::size_t>()) + 1);
      if (lines.empty()) {
        text += others.empty() ? ": no rule of this file defines it" : "";
      } else {
        text += ": defined on line";
        text += lines.size() > 1 ? "s" : "";
        for (std::size_t i = 0; i < lines.size() && i < 10; ++i) text += (i ? ", " : " ") + std::to_string(lines[i]);
      }
      parts.push_back(text);
    }
  }
  std::string word = wordAt(doc, offset);
  if (const DiagInfo* info = findDiagnostic(word))
    parts.push_back("`" + std::string(info->id) + "` (" + std::string(severityName(info->default_severity)) +
                    "): " + std::string(info->summary) + ". " + pageOf(std::string(info->id)));
  for (const auto& d : doc.diagnostics)
    if (offset >= d.begin && offset <= std::max(d.end, d.begin + 1))
      parts.push_back("[" + d.id + "] " + d.message + " — " + pageOf(d.id));
  if (parts.empty()) return Json(nullptr);
  std::string value;
  for (const auto& part : parts) value += (value.empty() ? "" : "\n\n---\n\n") + part;
  return {{"contents", {{"kind", "markdown"}, {"value", value}}}};
}

Json Server::definition(const Json& params) {
  Document& doc = document(params);
  LineIndex index(doc.text);
  const AtomUse* atom = atomAt(doc, index.offset(member(params, "position")));
  if (!atom) return Json(nullptr);
  Json locations = Json::array();
  for (const auto& use : doc.atoms)
    if (use.in_head && use.name == atom->name && use.arity == atom->arity)
      locations.push_back({{"uri", doc.uri}, {"range", index.range(use.begin, use.end)}});
  for (auto& location : handbookLocations(doc, atom->name, atom->arity, true)) locations.push_back(location);
  return locations.empty() ? Json(nullptr) : locations;
}

Json Server::documentSymbols(const Json& params) {
  Document& doc = document(params);
  LineIndex index(doc.text);
  Json symbols = Json::array();
  for (const auto& s : doc.statements) {
    Json range = index.range(s.begin, s.end);
    symbols.push_back({{"name", s.name.empty() ? s.detail : s.name},
                       {"detail", s.detail},
                       {"kind", s.kind},
                       {"range", range},
                       {"selectionRange", range}});
  }
  return symbols;
}

// The index of the knowledge base the document was checked against (nullptr: none, or unreadable).
const lsp::HandbookIndex* Server::handbookFor(const Document& doc) {
  if (doc.kb.empty()) return nullptr;
  auto it = handbooks_.find(doc.kb);
  if (it == handbooks_.end())
    it = handbooks_.emplace(doc.kb, lsp::HandbookIndex::build(doc.kb, options_.handbook_path)).first;
  return it->second.get();
}

// The rules of the handbook that define a predicate, for hover.
std::string Server::handbookRules(const lsp::HandbookIndex& handbook, const std::string& name, std::size_t arity) {
  constexpr std::size_t kShown = 6;
  std::vector<std::size_t> rules;
  for (const auto& use : handbook.uses())
    if (use.in_head && use.name == name && use.arity == arity &&
        std::find(rules.begin(), rules.end(), use.rule) == rules.end())
      rules.push_back(use.rule);
  if (rules.empty()) return "";
  LineIndex index(handbook.text());
  std::string lines;
  std::string text = "```asp\n";
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const auto& rule = handbook.rules()[rules[i]];
    lines += (i ? ", " : "") + std::to_string(index.line(rule.begin));
    if (i < kShown)
      text += oneLine(std::string_view(handbook.text()).substr(rule.begin, rule.end - rule.begin), 300) + "\n";
  }
  text += "```";
  std::string head = std::to_string(rules.size()) + " rule" + (rules.size() == 1 ? "" : "s") + " of " +
                     handbook.displayName() + " define" + (rules.size() == 1 ? "s" : "") + " it (line" +
                     (rules.size() == 1 ? " " : "s ") + lines + ")";
  if (rules.size() > kShown) head += "; the first " + std::to_string(kShown) + ":";
  return head + "\n" + text;
}

// Locations in the handbook of `name/arity`: its heads (definitions) or every use.
Json Server::handbookLocations(const Document& doc, const std::string& name, std::size_t arity, bool heads_only,
                               bool with_heads) {
  Json locations = Json::array();
  const lsp::HandbookIndex* handbook = handbookFor(doc);
  if (!handbook || handbook->uri().empty() || !handbook->mentions(name, arity)) return locations;
  LineIndex index(handbook->text());
  for (const auto& use : handbook->uses()) {
    if (use.name != name || use.arity != arity || (heads_only && !use.in_head) || (!with_heads && use.in_head))
      continue;
    locations.push_back({{"uri", handbook->uri()}, {"range", index.range(use.begin, use.end)}});
  }
  return locations;
}

Json Server::references(const Json& params) {
  Document& doc = document(params);
  LineIndex index(doc.text);
  const AtomUse* atom = atomAt(doc, index.offset(member(params, "position")));
  if (!atom) return Json(nullptr);
  bool declarations = true;
  if (params.contains("context") && params["context"].is_object() && params["context"].contains("includeDeclaration") &&
      params["context"]["includeDeclaration"].is_boolean())
    declarations = params["context"]["includeDeclaration"].get<bool>();
  const std::string name = atom->name;
  const std::size_t arity = atom->arity;
  Json locations = Json::array();
  for (const auto& use : doc.atoms)
    if (use.name == name && use.arity == arity && (declarations || !use.in_head))
      locations.push_back({{"uri", doc.uri}, {"range", index.range(use.begin, use.end)}});
  for (auto& location : handbookLocations(doc, name, arity, false, declarations)) locations.push_back(location);
  return locations;
}

}  // namespace humanav::cli::lsp
