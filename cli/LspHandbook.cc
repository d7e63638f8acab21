#include "cli/LspHandbook.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include "cli/LspText.h"
#include "ir/Ir.h"
#include "kb/KnowledgeBase.h"

namespace humanav::cli::lsp {

namespace {

std::optional<std::string> readWholeFile(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

std::unique_ptr<HandbookIndex> HandbookIndex::build(const std::string& kb, const std::string& checkout_handbook) {
  auto index = std::make_unique<HandbookIndex>();
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  std::optional<ir::Program> program;
  FileId file = kInvalidFile;
  if (kb == "builtin") {
    index->text_ = std::string(kb::handbookText());
    index->display_name_ = std::string(kb::kHandbookName);
    if (!checkout_handbook.empty() && readWholeFile(checkout_handbook) == index->text_)
      index->uri_ = pathToUri(checkout_handbook);
    file = sources.addBuffer(index->display_name_, index->text_, Origin::KnowledgeBase);
    program = kb::loadHandbookBuffer(file, sources, diagnostics, Dialect::Dlv);
  } else {
    auto text = readWholeFile(kb);
    if (!text) return nullptr;
    index->text_ = std::move(*text);
    std::error_code error;
    std::filesystem::path absolute = std::filesystem::absolute(kb, error);
    index->display_name_ = kb;
    index->uri_ = pathToUri(error ? kb : absolute.lexically_normal().string());
    file = sources.addBuffer(kb, index->text_, Origin::KnowledgeBase);
    program = kb::loadHandbookBuffer(file, sources, diagnostics, Dialect::Auto);
  }
  if (!program) return nullptr;
  auto inText = [&](const SourceRange& range, std::size_t& begin, std::size_t& end) {
    return spelledIn(sources, range, file, begin, end);
  };
  for (const ir::Statement& statement : program->statements) {
    Rule rule;
    if (!inText(statement.range, rule.begin, rule.end)) continue;
    index->rules_.push_back(rule);
    ir::forEachAtom(statement, [&](const ir::Atom& atom, bool in_head, bool /*positive*/) {
      Use use;
      if (!inText(atom.range, use.begin, use.end)) return;
      use.name = std::string(atom.predicate.str());
      use.arity = atom.arity();
      use.in_head = in_head;
      use.rule = index->rules_.size() - 1;
      index->uses_.push_back(std::move(use));
    });
  }
  return index;
}

bool HandbookIndex::defines(std::string_view name, std::size_t arity) const {
  return std::any_of(uses_.begin(), uses_.end(),
                     [&](const Use& u) { return u.in_head && u.name == name && u.arity == arity; });
}

bool HandbookIndex::mentions(std::string_view name, std::size_t arity) const {
  return std::any_of(uses_.begin(), uses_.end(), [&](const Use& u) { return u.name == name && u.arity == arity; });
}

}  // namespace humanav::cli::lsp
