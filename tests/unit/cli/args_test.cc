// The shared argument parser: spellings, repeated flags, stdin, help and usage errors.
#include "cli/Args.h"

#include <gtest/gtest.h>

#include <sstream>

namespace humanav::cli {
namespace {

ArgParser makeParser() {
  ArgParser args("solve", "humanav solve [options] FILE...", "Solves things.");
  args.option("-n", "N", "models", "1").alias("--models");
  args.option("--format", "FORMAT", "output format", "text").choices({"text", "json"});
  args.repeated("--include-path", "DIR", "include dirs");
  args.flag("--brave", "brave");
  args.optionalValue("-Werror", "ID", "warnings as errors");
  args.positionals("FILE", "inputs", 1);
  return args;
}

TEST(Args, ValuesInEverySpelling) {
  ArgParser args = makeParser();
  std::ostringstream err;
  ASSERT_EQ(args.parse({"-n", "3", "--format=json", "a.lp"}, err), ArgStatus::Ok) << err.str();
  EXPECT_EQ(args.value("-n"), "3");
  EXPECT_EQ(args.value("--format"), "json");
  ASSERT_EQ(args.parse({"-n0", "a.lp"}, err), ArgStatus::Ok);
  EXPECT_EQ(args.value("-n"), "0");
  ASSERT_EQ(args.parse({"--models", "7", "a.lp"}, err), ArgStatus::Ok);
  EXPECT_EQ(args.value("-n"), "7");
  ASSERT_EQ(args.parse({"a.lp"}, err), ArgStatus::Ok);
  EXPECT_EQ(args.value("-n"), "1") << "the fallback";
  EXPECT_FALSE(args.has("-n"));
}

TEST(Args, RepeatedFlagsKeepEveryValueInOrder) {
  ArgParser args = makeParser();
  std::ostringstream err;
  ASSERT_EQ(args.parse({"--include-path", "x", "a.lp", "--include-path=y", "b.lp"}, err), ArgStatus::Ok);
  EXPECT_EQ(args.values("--include-path"), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(args.positional(), (std::vector<std::string>{"a.lp", "b.lp"}));
}

TEST(Args, OptionalValueFlag) {
  ArgParser args = makeParser();
  std::ostringstream err;
  ASSERT_EQ(args.parse({"-Werror", "-Werror=unsafe-variable", "a.lp"}, err), ArgStatus::Ok);
  EXPECT_EQ(args.values("-Werror"), (std::vector<std::string>{"", "unsafe-variable"}));
  EXPECT_EQ(args.positional(), std::vector<std::string>{"a.lp"}) << "a bare -Werror must not eat the file";
}

TEST(Args, DashIsStandardInputAndDoubleDashEndsFlags) {
  ArgParser args = makeParser();
  std::ostringstream err;
  ASSERT_EQ(args.parse({"-", "--", "--brave"}, err), ArgStatus::Ok);
  EXPECT_EQ(args.positional(), (std::vector<std::string>{"-", "--brave"}));
  EXPECT_FALSE(args.has("--brave"));
}

TEST(Args, UsageErrors) {
  std::ostringstream err;
  EXPECT_EQ(makeParser().parse({"--bogus", "a.lp"}, err), ArgStatus::UsageError);
  EXPECT_NE(err.str().find("unknown flag '--bogus'"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("usage: humanav solve"), std::string::npos);
  EXPECT_EQ(makeParser().parse({"a.lp", "-n"}, err), ArgStatus::UsageError) << "missing value";
  EXPECT_EQ(makeParser().parse({"--format", "xml", "a.lp"}, err), ArgStatus::UsageError) << "not a choice";
  EXPECT_EQ(makeParser().parse({"--brave=1", "a.lp"}, err), ArgStatus::UsageError) << "a switch takes no value";
  EXPECT_EQ(makeParser().parse({}, err), ArgStatus::UsageError) << "FILE is required";
  EXPECT_EQ(makeParser().parse({"-Werror=", "a.lp"}, err), ArgStatus::UsageError);
}

TEST(Args, HelpWinsOverMissingPositionalsAndListsEveryFlag) {
  ArgParser args = makeParser();
  std::ostringstream err, out;
  ArgStatus status = args.parse({"--help"}, err);
  ASSERT_EQ(status, ArgStatus::Help);
  EXPECT_EQ(args.exitCode(status, out), 0);
  for (const char* text : {"usage: humanav solve", "-n, --models N", "--format FORMAT", "(text|json)",
                           "--include-path DIR", "-Werror[=ID]", "[default: 1]", "--help"})
    EXPECT_NE(out.str().find(text), std::string::npos) << text << "\n" << out.str();
  EXPECT_EQ(args.exitCode(ArgStatus::UsageError, out), 2);
}

TEST(Args, NumberParsing) {
  EXPECT_EQ(parseCount("0"), 0u);
  EXPECT_EQ(parseCount("42"), 42u);
  EXPECT_FALSE(parseCount("4x"));
  EXPECT_FALSE(parseCount("-1"));
  EXPECT_FALSE(parseCount(""));
  EXPECT_EQ(parseSeconds("0.5"), 0.5);
  EXPECT_FALSE(parseSeconds("-2"));
  EXPECT_FALSE(parseSeconds("soon"));
}

}  // namespace
}  // namespace humanav::cli
