// ir::split: absl::StrSplit on std::string_view, pieces viewing the text.
#include "ir/Split.h"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

using humanav::ir::split;
using humanav::ir::splitSkipEmpty;
using Pieces = std::vector<std::string_view>;

namespace {

TEST(Split, KeepsEmptyPieces) {
  EXPECT_EQ(split("a,,b,", ','), (Pieces{"a", "", "b", ""}));
  EXPECT_EQ(split("", '\n'), (Pieces{""}));
  EXPECT_EQ(split("one line", '\n'), (Pieces{"one line"}));
}

TEST(Split, SkipEmptyDropsThem) {
  EXPECT_EQ(splitSkipEmpty("a,,b,", ','), (Pieces{"a", "b"}));
  EXPECT_TRUE(splitSkipEmpty(",,,", ',').empty());
}

TEST(Split, PiecesViewTheTextItself) {
  std::string text("x\ny\0z\n", 6);  // a NUL inside a piece is kept
  Pieces pieces = split(text, '\n');
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[1].data(), text.data() + 2);
  EXPECT_EQ(pieces[1], std::string_view("y\0z", 3));
}

}  // namespace
