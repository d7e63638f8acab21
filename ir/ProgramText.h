// The one place where a value that came from outside (a scenario, a sensor event, `--expect`, an
// instruction) becomes ASP program text. Nothing else may paste a user string into a program:
// a value is either validated against its sort (a landmark is a name of the landmark sort, not a
// string) or quoted with the escapes of the target dialect, and what cannot be written safely is
// refused with a reason. docs/SECURITY.md explains why; tests/security/ tries to break out.
//
//   if (auto why = programtext::landmarkProblem("gas_station")) ...   // nullopt: a valid name
//   std::string text = programtext::atom("landmark", {Term::integer(2), Term::constant(gs)});
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "ir/Ir.h"
#include "ir/Sort.h"

namespace humanav::ir::programtext {

// How a string literal is written. Clingo: `"…"` with the escapes `\"`, `\\` and `\n` (clingo
// 5.4.1's lexer knows exactly these three). NoEscapes: DLV, DLV2 and ASP-Core-2 as DLV2 reads
// them: `"[^"]*"`, so a quote, a backslash or a line break cannot be written at all.
enum class StringStyle : std::uint8_t { Clingo, NoEscapes };

// The quoted literal, or nullopt with `why` set when the value cannot be written in that style.
// NUL is refused in both (clingo cuts a string at NUL: "a\0b" becomes "a"), and so are the other
// C0 control bytes and DEL in NoEscapes (a CR or line break would split the literal).
std::optional<std::string> quoteString(std::string_view value, StringStyle style, std::string* why = nullptr);

// A symbolic constant that every dialect reads as itself: [a-z][A-Za-z0-9_]*, not a keyword
// (`not`), at most kMaxNameBytes bytes.
inline constexpr std::size_t kMaxNameBytes = 64;
bool isConstantName(std::string_view text);

// A landmark name (the open sort Landmark of kb/schema.def): a lowercase ASCII letter, then
// lowercase letters, digits and '_' (`gas_station`, `bus_stop_2`), at most kMaxNameBytes bytes,
// not `not`. Strings are not landmark names. nullopt when valid, otherwise what is wrong.
std::optional<std::string> landmarkProblem(std::string_view text);
// How people write a landmark ("Gas station", "gas-station") as the name it means (`gas_station`):
// lowercase, spaces and '-' become '_'. The result must still pass landmarkProblem.
std::string normaliseLandmark(std::string_view text);
// One sentence for messages and docs: what a landmark name is.
std::string_view landmarkRule();

// Whether a ground term may be written as a value of `sort`: integers in the sort's range,
// constants of enumerated sorts, landmark names for Landmark. nullopt when it may, otherwise why.
std::optional<std::string> sortValueProblem(Sort sort, const Term& term, std::int64_t horizon = 0);

// The text of a ground term (integer, constant, string, function of those) in clingo syntax, or
// nullopt (with `why`) when a part cannot be written: a constant that is not a constant name, a
// string that cannot be quoted, a variable or an operation.
std::optional<std::string> groundTermText(const Term& term, std::string* why = nullptr);
// `predicate(arg,...)` from ground terms; nullopt (with `why`) as for groundTermText or when the
// predicate is not a constant name.
std::optional<std::string> groundAtomText(std::string_view predicate, std::span<const Term> args,
                                          std::string* why = nullptr);

// A short, printable rendering of untrusted text for a message: control bytes as \xNN, cut to
// `max_bytes` with "...". Used where a value is named in a diagnostic or a usage error.
std::string displayValue(std::string_view text, std::size_t max_bytes = 80);

}  // namespace humanav::ir::programtext
