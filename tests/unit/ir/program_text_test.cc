// ir/ProgramText: the only functions that turn user values into ASP text.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "ir/Diagnostic.h"
#include "ir/InputFile.h"
#include "ir/ProgramText.h"
#include "ir/Source.h"

namespace humanav::ir::programtext {
namespace {

TEST(QuoteString, ClingoEscapesQuoteBackslashAndNewline) {
  EXPECT_EQ(quoteString("a\").sensed(1,roundabout).x(\"", StringStyle::Clingo),
            "\"a\\\").sensed(1,roundabout).x(\\\"\"");
  EXPECT_EQ(quoteString("back\\slash\nline", StringStyle::Clingo), "\"back\\\\slash\\nline\"");
  EXPECT_EQ(quoteString("#script(lua) os.exit() #end.", StringStyle::Clingo), "\"#script(lua) os.exit() #end.\"");
}

TEST(QuoteString, RefusesNulEverywhere) {
  std::string why;
  EXPECT_FALSE(quoteString(std::string("a\0b", 3), StringStyle::Clingo, &why));
  EXPECT_NE(why.find("NUL"), std::string::npos);
  EXPECT_FALSE(quoteString(std::string("a\0b", 3), StringStyle::NoEscapes));
}

TEST(QuoteString, NoEscapesRefusesWhatCannotBeWritten) {
  EXPECT_EQ(quoteString("gas station", StringStyle::NoEscapes), "\"gas station\"");
  for (const std::string& bad : std::vector<std::string>{"a\"b", "a\\b", "a\nb", "a\rb", "a\x1b[2Jb"}) {
    std::string why;
    EXPECT_FALSE(quoteString(bad, StringStyle::NoEscapes, &why)) << bad;
    EXPECT_NE(why.find("no escapes"), std::string::npos);
  }
}

TEST(LandmarkName, AcceptsLowercaseNamesOnly) {
  EXPECT_FALSE(landmarkProblem("gas_station"));
  EXPECT_FALSE(landmarkProblem("bus_stop_2"));
  EXPECT_FALSE(landmarkProblem(std::string(64, 'a')));
  for (const std::string& bad : std::vector<std::string>{
           "", "Gas", "_x", "2nd", "a).cross_left(1", "a\").sensed(1,roundabout).x(\"", "gas station", "not", "x%y",
           "x.y", "caf\xc3\xa9", std::string(65, 'a'), std::string("a\0b", 3)})
    EXPECT_TRUE(landmarkProblem(bad)) << bad;
}

TEST(LandmarkName, NormalisesHowPeopleWriteIt) {
  EXPECT_EQ(normaliseLandmark("Gas station"), "gas_station");
  EXPECT_EQ(normaliseLandmark("bus-stop"), "bus_stop");
}

TEST(SortValue, StringsAreNoLandmarks) {
  EXPECT_TRUE(sortValueProblem(Sort::Landmark, Term::string(Symbol::intern("gas_station"))));
  EXPECT_FALSE(sortValueProblem(Sort::Landmark, Term::constant(Symbol::intern("gas_station"))));
  EXPECT_TRUE(sortValueProblem(Sort::Landmark, Term::constant(Symbol::intern("busStop"))));
  EXPECT_FALSE(sortValueProblem(Sort::Exit, Term::integer(3)));
  EXPECT_TRUE(sortValueProblem(Sort::Exit, Term::integer(5)));
  EXPECT_TRUE(sortValueProblem(Sort::JunctionKind, Term::constant(Symbol::intern("left"))));
}

TEST(GroundAtom, WritesValidatedTermsOnly) {
  Term ok[] = {Term::integer(2), Term::constant(Symbol::intern("roundabout"))};
  EXPECT_EQ(groundAtomText("sensed", ok), "sensed(2,roundabout)");
  Term string[] = {Term::integer(1), Term::string(Symbol::intern("a\"). p. q(\""))};
  EXPECT_EQ(groundAtomText("landmark", string), "landmark(1,\"a\\\"). p. q(\\\"\")");
  std::string why;
  Term bad_constant[] = {Term::constant(Symbol::intern("a).p(1"))};
  EXPECT_FALSE(groundAtomText("landmark", bad_constant, &why));
  EXPECT_NE(why.find("not a constant name"), std::string::npos);
  Term big[] = {Term::integer(2147483648LL)};
  EXPECT_FALSE(groundAtomText("p", big));
  EXPECT_FALSE(groundAtomText("p. q", ok));
  Term variable[] = {Term::variable(Symbol::intern("X"))};
  EXPECT_FALSE(groundAtomText("p", variable));
}

TEST(DisplayValue, EscapesControlsAndCuts) {
  EXPECT_EQ(displayValue("a\x1b]0;owned\x07"), "a\\x1b]0;owned\\x07");
  EXPECT_EQ(displayValue("x\xc2\x9b"
                         "2J"),
            "x\\x9b2J");
  EXPECT_EQ(displayValue(std::string(100, 'a'), 10), std::string(10, 'a') + "...");
}

TEST(Printable, EscapesWhatTheTerminalWouldRun) {
  EXPECT_EQ(printable("p(\x1b[2J)\t."), "p(\\x1b[2J)\t.");
  EXPECT_EQ(printable("caf\xc3\xa9"), "caf\xc3\xa9");
  EXPECT_EQ(printable("\xff\xc2\x85"), "\\xff\\xc2\\x85");
  EXPECT_EQ(printable("a\nb", true), "a\nb");
  EXPECT_EQ(printable("a\rb", true), "a\\x0db");
}

TEST(Columns, CountCodePointsSkipBomAndBreakAtLoneCr) {
  SourceManager sources;
  FileId utf8 = sources.addBuffer("e.lp", "p(\"\xc3\xa9\"). x y.\n");
  EXPECT_EQ(sources.presumed(utf8, 11).column, 11u);  // 'y' after one two-byte character
  FileId bom = sources.addBuffer("b.lp",
                                 "\xef\xbb\xbf"
                                 "a. x y.\n");
  EXPECT_EQ(sources.presumed(bom, 3).column, 1u);
  EXPECT_EQ(sources.lineText(bom, 1), "a. x y.");
  FileId cr = sources.addBuffer("c.lp", "a.\rb.\r\nc.\n");
  EXPECT_EQ(sources.presumed(cr, 3).line, 2u);
  EXPECT_EQ(sources.presumed(cr, 3).column, 1u);
  EXPECT_EQ(sources.presumed(cr, 7).line, 3u);
  EXPECT_EQ(sources.lineText(cr, 2), "b.");
}

TEST(ByteSize, ParsesSuffixes) {
  std::size_t bytes = 0;
  EXPECT_TRUE(parseByteSize("64M", bytes));
  EXPECT_EQ(bytes, std::size_t{64} << 20);
  EXPECT_TRUE(parseByteSize("1GiB", bytes));
  EXPECT_EQ(bytes, std::size_t{1} << 30);
  EXPECT_TRUE(parseByteSize("4096", bytes));
  EXPECT_EQ(bytes, 4096u);
  for (const char* bad : {"", "0", "-1", "12X", "M", "99999999999999999999999G"})
    EXPECT_FALSE(parseByteSize(bad, bytes)) << bad;
  EXPECT_EQ(formatBytes(std::size_t{64} << 20), "64 MiB");
}

TEST(InputFile, RefusesWhatIsNotARegularFileAndStopsAtTheLimit) {
  EXPECT_EQ(readInputFile("/tmp").status, ReadStatus::IoError);
  EXPECT_NE(readInputFile("/tmp").message.find("directory"), std::string::npos);
  EXPECT_EQ(readInputFile("/dev/zero").status, ReadStatus::IoError);
  EXPECT_EQ(readInputFile("/nonexistent/file.lp").status, ReadStatus::IoError);
  std::string path = ::testing::TempDir() + "/humanav_input_limit.lp";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("a. b. c.\n", f);
    std::fclose(f);
  }
  EXPECT_EQ(readInputFile(path, "", 4).status, ReadStatus::TooLarge);
  ReadResult ok = readInputFile(path, "", 9);
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(ok.text, "a. b. c.\n");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace humanav::ir::programtext
