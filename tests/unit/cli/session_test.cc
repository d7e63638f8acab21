// The shared input pipeline of the CLI: flags, reading files and stdin, LLM-reply detection.
#include "cli/Session.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace humanav::cli {
namespace {

struct Fixture {
  std::istringstream in;
  std::ostringstream out, err;
  CommandContext context{in, out, err};
  explicit Fixture(std::string input = {}) : in(std::move(input)) {}
};

std::optional<InputOptions> flags(const std::vector<std::string>& argv, std::ostream& err) {
  ArgParser args("test", "humanav test [options] FILE...", "A test command.");
  addInputFlags(args);
  args.positionals("FILE", "inputs");
  if (args.parse(argv, err) != ArgStatus::Ok) return std::nullopt;
  return readInputFlags(args, err);
}

TEST(CliSession, InputFlagsAreRead) {
  std::ostringstream err;
  auto options = flags({"--from", "dlv", "--include-path", "a", "--include-path=b", "-Werror=empty-input", "--no-warn",
                        "dialect-inferred", "--reply"},
                       err);
  ASSERT_TRUE(options) << err.str();
  EXPECT_EQ(options->parse.dialect, Dialect::Dlv);
  EXPECT_EQ(options->parse.include_paths, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(options->diagnostics.as_error, std::vector<std::string>{"empty-input"});
  EXPECT_FALSE(options->diagnostics.all_warnings_as_errors);
  EXPECT_EQ(options->diagnostics.disable, std::vector<std::string>{"dialect-inferred"});
  EXPECT_EQ(options->reply, ReplyMode::Always);
  ASSERT_TRUE(flags({"-Werror"}, err));
  EXPECT_TRUE(flags({"-Werror"}, err)->diagnostics.all_warnings_as_errors);
}

TEST(CliSession, UnknownDiagnosticIdsAndContradictoryFlagsAreUsageErrors) {
  std::ostringstream err;
  EXPECT_FALSE(flags({"--no-warn=bogus-id"}, err));
  EXPECT_NE(err.str().find("unknown diagnostic id 'bogus-id'"), std::string::npos) << err.str();
  EXPECT_FALSE(flags({"--reply", "--no-reply"}, err));
  EXPECT_FALSE(flags({"--from", "prolog"}, err));
}

TEST(CliSession, MissingFileIsAnIoError) {
  Fixture f;
  Session session(f.context, InputOptions{});
  LoadedProgram loaded = session.load({"/nonexistent/dir/rules.lp"});
  EXPECT_TRUE(loaded.io_failed);
  session.finish();
  EXPECT_NE(f.err.str().find("cannot read '/nonexistent/dir/rules.lp'"), std::string::npos) << f.err.str();
  EXPECT_NE(f.err.str().find("[io-error]"), std::string::npos);
}

TEST(CliSession, StandardInputIsReadOnce) {
  Fixture f("a.\nb :- a.\n");
  Session session(f.context, InputOptions{});
  LoadedProgram loaded = session.load({"-", "-"});
  EXPECT_TRUE(loaded.io_failed) << "the second '-' has nothing left to read";
  ASSERT_EQ(loaded.files.size(), 1u);
  EXPECT_EQ(session.sources().buffer(loaded.files[0].file).name, kStdinName);
  EXPECT_EQ(loaded.program.statements.size(), 2u);
}

TEST(CliSession, RepliesAreDetectedExtractedAndMappedBack) {
  Fixture f("Here is the program you asked for:\n```asp\na :- b\nb.\n```\nThat should work.\n");
  Session session(f.context, InputOptions{});
  LoadedProgram loaded = session.load({"-"});
  ASSERT_EQ(loaded.files.size(), 1u);
  EXPECT_TRUE(loaded.files[0].was_reply);
  EXPECT_NE(loaded.files[0].code, loaded.files[0].file);
  session.finish();
  EXPECT_TRUE(session.diagnostics().hasErrors());
  // The missing '.' is on line 3 of the reply (line 1 of the code).
  EXPECT_NE(f.err.str().find("<stdin>:3:"), std::string::npos) << f.err.str();
}

TEST(CliSession, PlainProgramsAreNotReplies) {
  Fixture f("% turn left first\ncross_left(1).\n");
  Session session(f.context, InputOptions{});
  LoadedProgram loaded = session.load({"-"});
  ASSERT_EQ(loaded.files.size(), 1u);
  EXPECT_FALSE(loaded.files[0].was_reply);
  EXPECT_EQ(loaded.program.statements.size(), 1u);
}

TEST(CliSession, NoReplyFlagParsesTheTextAsIs) {
  Fixture f("Here is the answer:\na.\n");
  InputOptions options;
  options.reply = ReplyMode::Never;
  Session session(f.context, options);
  session.load({"-"});
  session.finish();
  EXPECT_TRUE(session.diagnostics().hasErrors()) << "prose is not ASP";
}

TEST(CliSession, MarkdownFilesAreRepliesEvenWithoutProse) {
  std::filesystem::path path = std::filesystem::temp_directory_path() / "humanav-pipeline-test.md";
  std::ofstream(path) << "a.\n";
  Fixture f;
  Session session(f.context, InputOptions{});
  LoadedProgram loaded = session.load({path.string()});
  std::filesystem::remove(path);
  ASSERT_EQ(loaded.files.size(), 1u);
  EXPECT_TRUE(loaded.files[0].was_reply);
  EXPECT_EQ(loaded.program.statements.size(), 1u);
}

TEST(CliSession, JsonDiagnosticsOnRequest) {
  Fixture f("a :- b\n");
  InputOptions options;
  options.diagnostics_format = DiagnosticFormat::Json;
  Session session(f.context, options);
  session.load({"-"});
  session.finish();
  EXPECT_EQ(f.err.str().rfind("{\"diagnostics\": [", 0), 0u) << f.err.str();
  EXPECT_NE(f.err.str().find("\"errors\": 1"), std::string::npos) << f.err.str();
}

}  // namespace
}  // namespace humanav::cli
