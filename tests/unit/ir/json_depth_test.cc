// ir::jsonDepth: the nesting pre-scan in front of every parse of untrusted JSON.
#include <gtest/gtest.h>

#include <string>

#include "ir/JsonDepth.h"

using humanav::ir::jsonDepth;
using humanav::ir::kMaxJsonDepth;

namespace {

TEST(JsonDepth, CountsArraysAndObjects) {
  EXPECT_EQ(jsonDepth(""), 0u);
  EXPECT_EQ(jsonDepth("42"), 0u);
  EXPECT_EQ(jsonDepth("{}"), 1u);
  EXPECT_EQ(jsonDepth(R"({"a":[1,{"b":2}]})"), 3u);
  EXPECT_EQ(jsonDepth("[[]][[[]]][]"), 3u);  // siblings do not add up
}

TEST(JsonDepth, IgnoresBracketsInStrings) {
  EXPECT_EQ(jsonDepth(R"({"a":[1,{"b":"[[[["}]})"), 3u);
  EXPECT_EQ(jsonDepth(R"(["]]]]", "{{{{"])"), 1u);
  EXPECT_EQ(jsonDepth("\"" + std::string(100000, '[') + "\""), 0u);
}

TEST(JsonDepth, EscapedQuotesDoNotEndAString) {
  EXPECT_EQ(jsonDepth(R"("\"[")"), 0u);
  EXPECT_EQ(jsonDepth(R"(["\\\"[[", "x"])"), 1u);  // \\ then \" : still inside the string
  EXPECT_EQ(jsonDepth(R"(["\\", [[1]]])"), 3u);    // \\ is one backslash: the quote after it ends the string
  EXPECT_EQ(jsonDepth("\"\\"), 0u);                // a backslash at the very end reads nothing past the text
  EXPECT_EQ(jsonDepth("[\"unterminated [[["), 1u);
}

TEST(JsonDepth, StopsOncePastTheLimit) {
  std::string hostile(100000, '[');
  std::size_t at = 0;
  EXPECT_EQ(jsonDepth(hostile, kMaxJsonDepth, &at), kMaxJsonDepth + 1);
  EXPECT_EQ(at, kMaxJsonDepth);  // the 65th '[' is the one that passed the limit
  EXPECT_EQ(jsonDepth(std::string(1000, '['), 3, &at), 4u);
  EXPECT_EQ(at, 3u);
  EXPECT_EQ(jsonDepth("[", 0, &at), 1u);
  EXPECT_EQ(at, 0u);
  EXPECT_EQ(jsonDepth(std::string(100000, '{') + std::string(100000, '}'), 10), 11u);
}

TEST(JsonDepth, TheLimitItselfIsAccepted) {
  std::string at_limit = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  std::size_t at = 12345;
  EXPECT_EQ(jsonDepth(at_limit, kMaxJsonDepth, &at), kMaxJsonDepth);
  EXPECT_EQ(at, 12345u);  // untouched when the limit is not passed
}

TEST(JsonDepth, AClosingBracketThatClosesNothingEndsTheScan) {
  // A parser fails at the stray bracket, before it could reach the nesting behind it.
  EXPECT_EQ(jsonDepth("]" + std::string(100000, '[')), 0u);
  EXPECT_EQ(jsonDepth("[[]]}" + std::string(100000, '[')), 2u);
  EXPECT_EQ(jsonDepth("[\"]\"]" + std::string(3, '[')), 3u);  // the quoted ] closes nothing: no stop
}

}  // namespace
