// `humanav lsp`: code actions (quick fixes, fix all, emit as clingo / DLV) and formatting.
#include "cli/LspServerImpl.h"

namespace humanav::cli::lsp {

Json Server::codeActions(const Json& params) {
  Document& doc = document(params);
  LineIndex index(doc.text);
  const Json& range = member(params, "range");
  std::size_t begin = index.offset(member(range, "start")), end = index.offset(member(range, "end"));
  Json actions = Json::array();
  for (const auto& d : doc.diagnostics) {
    if (!wanted(params, "quickfix")) break;
    if (d.fixes.empty() || d.end < begin || d.begin > end) continue;
    Json edits = Json::array();
    std::string title;
    for (const auto& fix : d.fixes) {
      edits.push_back({{"range", index.range(fix.begin, fix.end)}, {"newText", fix.replacement}});
      std::string old = doc.text.substr(fix.begin, fix.end - fix.begin);
      std::string what = fix.begin == fix.end ? "insert '" + fix.replacement + "'"
                         : fix.replacement.empty()
                             ? "delete '" + oneLine(old, 40) + "'"
                             : "replace '" + oneLine(old, 40) + "' with '" + oneLine(fix.replacement, 40) + "'";
      title += (title.empty() ? "" : ", ") + what;
    }
    actions.push_back({{"title", title + " [" + d.id + "]"},
                       {"kind", "quickfix"},
                       {"diagnostics", Json::array({d.lsp})},
                       {"isPreferred", true},
                       {"edit", {{"changes", {{doc.uri, edits}}}}}});
  }
  if ((!actions.empty() || hasFixes(doc)) && wanted(params, "source.fixAll")) {
    Json all = fixAll(doc);
    if (!all.is_null()) actions.push_back(all);
  }
  if (doc.text.size() <= options_.max_document_bytes) {
    if (wanted(params, kEmitClingoKind))
      if (auto action = emitAction(doc, Dialect::Clingo)) actions.push_back(*action);
    if (wanted(params, kEmitDlvKind))
      if (auto action = emitAction(doc, Dialect::Dlv)) actions.push_back(*action);
  }
  return actions;
}

bool Server::hasFixes(const Document& doc) {
  return std::any_of(doc.diagnostics.begin(), doc.diagnostics.end(), [](const auto& d) { return !d.fixes.empty(); });
}

// What `humanav fix` would do to the document (passes/Repair.h, with the document's knowledge
// base): the whole text replaced by the repaired program. Computed once per version.
Json Server::fixAll(Document& doc) {
  if (doc.fix_all && doc.fix_all->first == doc.version) return doc.fix_all->second;
  QuietSession quiet(dialect_);
  Session& session = quiet.session;
  FileId file = session.sources().addBuffer(doc.name, doc.text);
  passes::RepairOptions options;
  options.parse.dialect = dialect_;
  std::optional<passes::Knowledge> knowledge;
  if (doc.kb == "builtin") {
    knowledge = passes::Knowledge::builtin();
  } else if (!doc.kb.empty()) {
    auto program = kb::loadHandbook(session.sources(), session.diagnostics(), doc.kb, Dialect::Auto);
    if (program) knowledge = passes::Knowledge::fromProgram(*program, doc.kb);
  }
  options.knowledge = knowledge ? &*knowledge : nullptr;
  options.horizon = horizon_;
  passes::RepairResult repaired = passes::repair(file, session.sources(), session.diagnostics(), options);
  session.finish();
  Json action(nullptr);
  if (repaired.failure == passes::RepairResult::Failure::None && !repaired.changes.empty() &&
      repaired.text != doc.text) {
    LineIndex index(doc.text);
    std::string title = "fix all: " + std::to_string(repaired.changes.size()) + " repair" +
                        (repaired.changes.size() == 1 ? "" : "s") + " (what humanav fix does)";
    action = {
        {"title", title},
        {"kind", "source.fixAll"},
        {"edit",
         {{"changes",
           {{doc.uri, Json::array({{{"range", index.range(0, doc.text.size())}, {"newText", repaired.text}}})}}}}}};
  }
  doc.fix_all = std::make_pair(doc.version, action);
  return action;
}

// The emitter in the document's own dialect; refused (RequestFailed, and logged) rather than
// losing text: a reply's prose, what does not parse, a comment the emitter would drop.
Json Server::formatting(const Json& params) {
  Document& doc = document(params);
  if (doc.text.size() > options_.max_document_bytes)
    throw RequestFailed("the document is " + std::to_string(doc.text.size()) + " bytes; formatting stops at " +
                        std::to_string(options_.max_document_bytes) + " bytes");
  lsp::EmittedDocument formatted = lsp::formatDocument(doc.name, doc.text, dialect_);
  if (!formatted.ok) throw RequestFailed("formatting refused: " + formatted.problem);
  if (formatted.text == doc.text) return Json::array();
  // One edit over the lines that differ: the lines before and after it (and the cursor and marks
  // on them) stay as they are.
  const std::string& old_text = doc.text;
  const std::string& new_text = formatted.text;
  std::size_t prefix = 0;  // bytes of whole equal lines at the start
  for (std::size_t i = 0; i < old_text.size() && i < new_text.size() && old_text[i] == new_text[i]; ++i)
    if (old_text[i] == '\n') prefix = i + 1;
  std::size_t suffix = 0;  // bytes of whole equal lines at the end, not overlapping the prefix
  for (std::size_t i = 1; i <= old_text.size() - prefix && i <= new_text.size() - prefix &&
                          old_text[old_text.size() - i] == new_text[new_text.size() - i];
       ++i)
    if (old_text[old_text.size() - i] == '\n') suffix = i - 1;
  LineIndex index(old_text);
  return Json::array({{{"range", index.range(prefix, old_text.size() - suffix)},
                       {"newText", new_text.substr(prefix, new_text.size() - suffix - prefix)}}});
}

const lsp::EmittedDocument& Server::emittedAs(Document& doc, Dialect target) {
  auto it = doc.emitted.find(target);
  if (it == doc.emitted.end() || it->second.first != doc.version)
    it = doc.emitted
             .insert_or_assign(target,
                               std::make_pair(doc.version, lsp::emitDocument(doc.name, doc.text, dialect_, target)))
             .first;
  return it->second.second;
}

// A file next to the document that neither exists nor is open: x.lp -> x.clingo.lp, x.dlv.dl
// (x.clingo-2.lp, ... when taken). "" when the document is no file.
std::string Server::newFileFor(const Document& doc, Dialect target) {
  if (!doc.uri.starts_with("file://")) return "";
  std::filesystem::path path(doc.name);
  std::string stem = (path.parent_path() / path.stem()).string();
  std::string middle = target == Dialect::Dlv ? ".dlv" : ".clingo";
  std::string extension = target == Dialect::Dlv ? ".dl" : ".lp";
  for (int n = 1; n <= 100; ++n) {
    std::string candidate = stem + middle + (n == 1 ? "" : "-" + std::to_string(n)) + extension;
    std::error_code error;
    if (!std::filesystem::exists(candidate, error) && !error && !documents_.count(pathToUri(candidate)))
      return candidate;
  }
  return "";
}

// "emit as clingo / DLV": the program `humanav emit --to D` prints, as a new document when the
// client can create files (CreateFile + TextDocumentEdit), else replacing this document's text.
std::optional<Json> Server::emitAction(Document& doc, Dialect target) {
  const char* kind = target == Dialect::Dlv ? kEmitDlvKind : kEmitClingoKind;
  std::string title = target == Dialect::Dlv ? "emit as DLV" : "emit as clingo";
  const lsp::EmittedDocument& emitted = emittedAs(doc, target);
  if (!emitted.ok) {
    if (!client_shows_disabled_) return std::nullopt;
    return Json{{"title", title}, {"kind", kind}, {"disabled", {{"reason", emitted.problem}}}};
  }
  std::string note;
  if (!emitted.dlv_options.empty()) {
    note = " (run DLV with";
    for (const auto& option : emitted.dlv_options) note += " " + option;
    note += ")";
  }
  std::string file = client_creates_files_ ? newFileFor(doc, target) : "";
  if (!file.empty()) {
    std::string uri = pathToUri(file);
    Json edit = {{"range", {{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", 0}, {"character", 0}}}}},
                 {"newText", emitted.text}};
    // The name is free (newFileFor); should a file appear there before the edit is applied, it is
    // kept: ignoreIfExists leaves it, and the program is inserted at its top (Neovim 0.7 empties an
    // existing file unless ignoreIfExists is true, whatever overwrite says).
    Json changes =
        Json::array({{{"kind", "create"}, {"uri", uri}, {"options", {{"overwrite", false}, {"ignoreIfExists", true}}}},
                     {{"textDocument", {{"uri", uri}, {"version", nullptr}}}, {"edits", Json::array({edit})}}});
    return Json{{"title", title + ": a new document " + std::filesystem::path(file).filename().string() + note},
                {"kind", kind},
                {"edit", {{"documentChanges", changes}}}};
  }
  LineIndex index(doc.text);
  return Json{
      {"title", title + " (replaces this document's text)" + note},
      {"kind", kind},
      {"edit",
       {{"changes",
         {{doc.uri, Json::array({{{"range", index.range(0, doc.text.size())}, {"newText", emitted.text}}})}}}}}};
}

// Whether a code action of `kind` was asked for (context.only; none: every kind).
bool Server::wanted(const Json& params, const std::string& kind) {
  if (!params.contains("context") || !params["context"].is_object() || !params["context"].contains("only") ||
      !params["context"]["only"].is_array())
    return true;
  for (const auto& only : params["context"]["only"]) {
    if (!only.is_string()) continue;
    const std::string prefix = only.get<std::string>();
    if (kind == prefix || (kind.starts_with(prefix) && kind[prefix.size()] == '.')) return true;
  }
  return false;
}

}  // namespace humanav::cli::lsp
