// The emitters for `humanav lsp`: a document as `humanav emit --to D` writes it (the "emit as
// clingo / DLV" code actions), and as formatting in its own dialect, where a comment the emitter
// would not carry over makes the formatting refuse instead of deleting the user's text.
#pragma once

#include <string>
#include <vector>

#include "ir/Ir.h"

namespace humanav::cli::lsp {

struct EmittedDocument {
  bool ok = false;
  std::string text;     // the program in the target dialect (ok)
  std::string problem;  // why there is none (not ok): the first error, e.g. "3:5: expected '.'"
  bool was_reply = false;
  Dialect target = Dialect::Auto;        // the dialect written
  std::vector<std::string> dlv_options;  // what DLV needs to show what the program shows (as emit says)
};

// What `humanav emit --from FROM --to TARGET NAME` prints for `text` under the file name `name`
// (a .md name or a reply-like text is an LLM reply: its code is cut out). `target` Auto: the
// dialect the text is read as (as `fix` without --to).
EmittedDocument emitDocument(const std::string& name, const std::string& text, Dialect from, Dialect target);

// The comments of `text` (`% ...` lines and clingo's `%* ... *%` blocks), each as its words joined
// by single spaces, in order. Text in string constants is no comment.
std::vector<std::string> commentsOf(const std::string& text);

// The document formatted: the program in the dialect it is read as, comments kept. Not ok for an
// LLM reply (the prose would go), a document with errors (what does not parse would go), or when a
// comment of the document is not in the formatted text, in order (the emitter would drop it).
EmittedDocument formatDocument(const std::string& name, const std::string& text, Dialect from);

}  // namespace humanav::cli::lsp
