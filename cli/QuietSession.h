// A Session (cli/Session.h) of the language server's own for the CLI's checks, repairs and
// emitters: what they would write to the terminal goes into strings the server drops.
#pragma once

#include <sstream>

#include "cli/Command.h"
#include "cli/Session.h"

namespace humanav::cli {

struct QuietSession {
  explicit QuietSession(Dialect dialect) : session(context, inputFor(dialect)) { session.useTextOutput(out); }
  static InputOptions inputFor(Dialect dialect) {
    InputOptions input;
    input.parse.dialect = dialect;
    return input;
  }
  std::istringstream in;
  std::ostringstream out, err;
  CommandContext context{in, out, err};
  Session session;
};

}  // namespace humanav::cli
