// The reader's driver (frontend/nl/Instruction.h): lexes, splits into clauses, and hands each to
// the clause parser or, when it is not an action, sets it aside with the reason (an orientation at
// the start, road following, a description whose landmark is kept as a sighting).
#include <fmt/format.h>

#include "frontend/nl/ClauseParser.h"
#include "frontend/nl/ClauseSplitter.h"
#include "frontend/nl/Instruction.h"
#include "frontend/nl/IrBuilder.h"
#include "frontend/nl/Lexer.h"
#include "frontend/nl/Lexicon.h"

namespace humanav::frontend {

using namespace instruction;

namespace {

bool isWordAt(const std::vector<Token>& t, std::size_t k, std::size_t end, std::string_view w) {
  return k < end && t[k].kind == Tok::Word && t[k].text == w;
}

// The landmark a description names: the words after its first article, up to a verb or "on".
std::string describedLandmark(const std::vector<Token>& t, std::size_t begin, std::size_t end) {
  std::size_t k = begin;
  while (k < end && !(t[k].kind == Tok::Word && (t[k].text == "the" || t[k].text == "a" || t[k].text == "an"))) ++k;
  if (k == end) {
    // "passing Starbucks on your left": the word after the gerund.
    k = begin;
    if (k < end && t[k].kind == Tok::Word && t[k].text.ends_with("ing")) ++k;
    --k;
  }
  ++k;
  std::string name;
  int words = 0;
  while (k < end && t[k].kind == Tok::Word && words < 3) {
    const std::string& w = t[k].text;
    if (w == "is" || w == "are" || w == "will" || w == "on" || w == "at" || w == "to" || w == "in" || w == "right" ||
        w == "left" || w == "there" || w == "ahead" || w == "by" || w == "of" || w == "with")
      break;
    if (isLandmarkAdjective(w) && name.empty()) {
      ++k;
      continue;
    }
    std::string part = w;
    for (char& c : part)
      if (c == '-') c = '_';
    std::erase(part, '\'');
    name += (name.empty() ? "" : "_") + part;
    ++words;
    ++k;
  }
  return name;
}

std::vector<Token> clauseTokens(const std::vector<Token>& tokens, const Clause& clause) {
  std::vector<Token> out(tokens.begin() + static_cast<std::ptrdiff_t>(clause.begin),
                         tokens.begin() + static_cast<std::ptrdiff_t>(clause.end));
  // Gerunds read as their verbs: "before turning right", "the second turning on the left".
  for (Token& token : out) {
    static const std::pair<std::string_view, std::string_view> gerunds[] = {
        {"turning", "turn"}, {"taking", "take"},  {"making", "make"},   {"hanging", "hang"},
        {"bearing", "bear"}, {"heading", "head"}, {"stopping", "stop"}, {"crossing", "cross"}};
    for (auto [gerund, verb] : gerunds)
      if (token.kind == Tok::Word && token.text == gerund) token.text = verb;
  }
  Token end;
  end.kind = Tok::End;
  end.begin = end.end = tokens[clause.end].begin;
  out.push_back(end);
  return out;
}

}  // namespace

std::optional<ir::ManeuverSequence> readInstruction(FileId file, const SourceManager& sources,
                                                    DiagnosticEngine& diagnostics, ReadingReport& report,
                                                    const InstructionLimits& limits) {
  std::string_view text = sources.text(file);
  if (text.size() > limits.max_bytes) {
    diagnostics.report(
        DiagId::LimitExceeded, {file, 0, 0},
        fmt::format("the instruction is {} bytes long; at most {} are read", text.size(), limits.max_bytes));
    return std::nullopt;
  }
  std::vector<Token> tokens = lex(text);
  std::vector<Clause> clauses = splitClauses(tokens);
  if (clauses.empty()) {
    diagnostics.report(DiagId::InstructionSyntax, {file, 0, 0},
                       "the instruction is empty; expected a maneuver such as 'turn left at the next junction'");
    return std::nullopt;
  }
  Builder builder(file, diagnostics, limits);
  ClauseContext context;
  context.report = &report;
  auto span = [&](const Clause& c) -> SourceRange { return {file, tokens[c.begin].begin, tokens[c.end - 1].end}; };
  auto unused = [&](const Clause& c, std::string why) {
    SourceRange r = span(c);
    report.unused.push_back({std::string(sources.text(r)), r, std::move(why)});
  };
  for (const Clause& clause : clauses) {
    SourceRange where = span(clause);
    switch (clause.kind) {
      case ClauseKind::Orientation:
        if (builder.hasSteps()) {
          builder.refuse(where,
                         "an orientation ('so that ... is behind you', 'face ...') belongs at the start; here "
                         "it may be a turn at a junction; say 'turn left at the next junction'");
          return std::nullopt;
        }
        if (clause.leaves_here) {
          builder.refuse(where,
                         "'out of here' names no place to leave: the turn may be onto the road or at a junction; "
                         "say 'out of the car park' or 'at the first junction'");
          return std::nullopt;
        }
        unused(clause, "orientation at the start: how the car faces, not a maneuver at a junction");
        context.after_leaving = clause.leaves_a_place;
        continue;
      case ClauseKind::RoadFollowing: {
        // "follow the road ... until the lights": the part from "until" sends the car there.
        std::size_t until = clause.begin;
        while (
            until < clause.end &&
            !(isWordAt(tokens, until, clause.end, "until") || isWordAt(tokens, until, clause.end, "till") ||
              (isWordAt(tokens, until, clause.end, "to") && isWordAt(tokens, until + 1, clause.end, "the") &&
               !isWordAt(tokens, until + 2, clause.end, "left") && !isWordAt(tokens, until + 2, clause.end, "right"))))
          ++until;
        if (until == clause.end) {
          unused(clause, "road following: the car stays on the road as it bends, no maneuver at a junction");
          continue;
        }
        Clause rest = clause;
        rest.begin = until;
        Clause head = clause;
        head.end = until;
        if (head.end > head.begin) unused(head, "road following: the car stays on the road as it bends");
        std::vector<Token> sub = clauseTokens(tokens, rest);
        Token go;  // read as "go until ...": the car is sent there
        go.kind = Tok::Word;
        go.text = "go";
        go.begin = go.end = sub.front().begin;
        sub.insert(sub.begin(), go);
        if (!parseActionClause(sub, file, diagnostics, builder, context)) return std::nullopt;
        continue;
      }
      case ClauseKind::Description: {
        std::size_t unsafe = firstUnsafeWord(tokens, clause.begin, clause.end);
        if (unsafe != clause.end) {
          builder.refuse(where, "this description names '" + tokens[unsafe].text +
                                    "', so it cannot be skipped, and it is not read as a maneuver; say the maneuver "
                                    "with its junction ('turn left at the next junction')");
          return std::nullopt;
        }
        std::string landmark = describedLandmark(tokens, clause.begin, clause.end);
        bool at_junction =
            isWordAt(tokens, clause.begin, clause.end, "where") || isWordAt(tokens, clause.begin, clause.end, "with");
        if (!landmark.empty()) builder.sight(landmark, !at_junction, where);
        unused(clause, landmark.empty() ? "description: nothing to do at a junction"
                                        : "description: kept as a sighting of the " + landmark);
        continue;
      }
      case ClauseKind::Arrival:
        if (!builder.stopHere(where, "")) return std::nullopt;
        unused(clause, "arrival: the drive ends after the last maneuver");
        continue;
      case ClauseKind::Action: break;
    }
    std::vector<Token> sub = clauseTokens(tokens, clause);
    if (!parseActionClause(sub, file, diagnostics, builder, context)) return std::nullopt;
  }
  auto sequence = builder.finish({file, tokens.front().begin, tokens.back().end});
  for (auto& span : report.unused)  // as written, not lower-cased
    if (span.range.valid()) span.text = std::string(sources.text(span.range));
  return sequence;
}

std::optional<ir::ManeuverSequence> compileInstruction(FileId file, const SourceManager& sources,
                                                       DiagnosticEngine& diagnostics, const InstructionLimits& limits) {
  ReadingReport report;
  return readInstruction(file, sources, diagnostics, report, limits);
}

}  // namespace humanav::frontend
