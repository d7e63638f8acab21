// The knowledge base a document is checked against, indexed for `humanav lsp`: where each
// predicate is defined (rule heads) and used in the handbook's text, and the rules themselves, so
// that hover shows the rules that define a KB predicate and definition / references go into the
// handbook. Built once per knowledge base (the embedded handbook or a --kb file) and kept.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace humanav::cli::lsp {

class HandbookIndex {
 public:
  struct Use {
    std::string name;
    std::size_t arity = 0;
    std::size_t begin = 0, end = 0;  // byte offsets of the atom in text()
    bool in_head = false;
    std::size_t rule = 0;  // index into rules()
  };
  struct Rule {
    std::size_t begin = 0, end = 0;  // byte offsets of the statement in text()
  };

  // `kb` is "builtin" (the embedded handbook) or a knowledge-base file. `checkout_handbook` is the
  // checkout's kb/handbook.dl ("" none): the embedded handbook's locations point there when its
  // bytes are the embedded ones. nullptr when the knowledge base cannot be read or parsed.
  static std::unique_ptr<HandbookIndex> build(const std::string& kb, const std::string& checkout_handbook);

  // Where locations point: a file:// URI of the text on disk, or "" when no file holds these bytes
  // (an installed binary without a checkout): then only hover shows the rules.
  const std::string& uri() const { return uri_; }
  const std::string& text() const { return text_; }
  const std::string& displayName() const { return display_name_; }
  const std::vector<Use>& uses() const { return uses_; }
  const std::vector<Rule>& rules() const { return rules_; }
  bool defines(std::string_view name, std::size_t arity) const;
  bool mentions(std::string_view name, std::size_t arity) const;

 private:
  std::string uri_, text_, display_name_;
  std::vector<Use> uses_;
  std::vector<Rule> rules_;
};

}  // namespace humanav::cli::lsp
