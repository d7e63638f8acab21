// A small command-line parser shared by every subcommand, so that all of them accept flags the same
// way and print the same kind of help and usage errors.
//
//   ArgParser args("solve", "humanav solve [options] FILE...", "Solve ASP programs.");
//   args.option("-n", "N", "stop after N models (0 = all)", "1").alias("--models");
//   args.repeated("--include-path", "DIR", "allow #include below DIR");
//   args.flag("--brave", "print brave consequences");
//   args.optionalValue("-Werror", "ID", "turn warnings (or only ID) into errors");
//   args.positionals("FILE", "input files; '-' reads standard input", /*min=*/1);
//   if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
//     return args.exitCode(status, context.out);   // prints help for --help, usage errors exit 2
//
// Accepted spellings: `--flag`, `--opt VALUE`, `--opt=VALUE`, `-n N`, `-nN` (one-letter options),
// `-Werror` / `-Werror=ID` (optional values are only ever attached with '='), `--` ends the flags,
// and a lone `-` is a positional (standard input). An unknown flag, and a one-value flag given twice,
// is a usage error.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace humanav::cli {

enum class ArgStatus : std::uint8_t { Ok, Help, UsageError };

class ArgParser {
 public:
  ArgParser(std::string command, std::string usage, std::string description);

  // A boolean switch.
  ArgParser& flag(std::string name, std::string help);
  // A flag with one value, given at most once (a second occurrence is a usage error). `fallback` is
  // shown in --help and returned by value().
  ArgParser& option(std::string name, std::string value_name, std::string help, std::string fallback = {});
  // A flag that may be given several times; all values are kept in order.
  ArgParser& repeated(std::string name, std::string value_name, std::string help);
  // A flag that may stand alone or carry `=VALUE` (like -Werror / -Werror=ID); repeatable.
  ArgParser& optionalValue(std::string name, std::string value_name, std::string help);
  // Another spelling of the flag declared last.
  ArgParser& alias(std::string name);
  // Restricts the values of the option declared last (checked by parse()).
  ArgParser& choices(std::vector<std::string> allowed);
  // Positional arguments; parse() fails when fewer than `min` are given.
  ArgParser& positionals(std::string value_name, std::string help, std::size_t min = 0);

  // Parses the arguments that follow the subcommand name. Usage errors are written to `err`.
  ArgStatus parse(const std::vector<std::string>& args, std::ostream& err);

  bool has(std::string_view name) const;                         // given at least once
  std::size_t count(std::string_view name) const;                // how often given
  std::string value(std::string_view name) const;                // last value, or the fallback
  std::vector<std::string> values(std::string_view name) const;  // every value, in order ("" for a bare optionalValue)
  const std::vector<std::string>& positional() const { return positional_; }

  void printHelp(std::ostream& out) const;
  // Turns a non-Ok status into the command's exit code: Help prints help to `out` and gives 0,
  // UsageError gives 2 (the message was already written by parse()).
  int exitCode(ArgStatus status, std::ostream& out) const;
  // Writes "humanav CMD: MESSAGE" and the usage line to `err`; returns the usage exit code (2).
  int usageError(std::ostream& err, std::string_view message) const;

  const std::string& command() const { return command_; }

 private:
  enum class Kind : std::uint8_t { Flag, Option, Repeated, OptionalValue };
  struct Spec {
    std::vector<std::string> names;
    Kind kind;
    std::string value_name;
    std::string help;
    std::string fallback;
    std::vector<std::string> choices;
  };
  struct Occurrence {
    std::size_t spec;
    std::string value;
  };

  const Spec* find(std::string_view name, std::size_t* index = nullptr) const;
  std::size_t specIndex(std::string_view name) const;  // npos when unknown

  std::string command_;
  std::string usage_;
  std::string description_;
  std::vector<Spec> specs_;
  std::vector<Occurrence> given_;
  std::vector<std::string> positional_;
  std::string positional_name_;
  std::string positional_help_;
  std::size_t positional_min_ = 0;
  bool positionals_allowed_ = false;
};

// Strict number parsing for flag values (the whole text must be a number).
std::optional<std::uint64_t> parseCount(std::string_view text);  // "0", "10"
std::optional<double> parseSeconds(std::string_view text);       // "2", "0.5"

}  // namespace humanav::cli
