// A small SVG 1.1 writer: elements, attributes and text, every value XML-escaped. The drawings of
// planner/PlanPicture.h are built with it; it knows nothing about plans.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace humanav::planner {

// `text` safe inside XML 1.0 character data and quoted attributes: & < > " ' become entities, and
// what XML 1.0 cannot hold at all (C0 controls but tab and line feed, invalid UTF-8) is written as
// the visible escape \xNN, as diagnostics write it (ir/Diagnostic.h, printable); so are the
// bidirectional controls, which would reorder what is shown around a name.
std::string xmlEscape(std::string_view text);

using SvgAttribute = std::pair<std::string_view, std::string>;
using SvgAttributes = std::initializer_list<SvgAttribute>;

// A number as an attribute value: at most two decimals, no exponent, no trailing zeros.
std::string svgNumber(double value);

class SvgWriter {
 public:
  // Opens the <svg> element (with its namespace, so it also stands inside HTML) and its <title>.
  SvgWriter(double width, double height, std::string_view title, bool xml_declaration = true);
  void open(std::string_view tag, SvgAttributes attributes = {});
  void close();  // the innermost open element
  void leaf(std::string_view tag, SvgAttributes attributes);
  void text(std::string_view content, SvgAttributes attributes) { element("text", content, attributes); }
  void element(std::string_view tag, std::string_view content, SvgAttributes attributes);  // <tag ...>content</tag>
  // Closes every open element and returns the document.
  std::string finish();

 private:
  void start(std::string_view tag, SvgAttributes attributes);
  std::string out_;
  std::vector<std::string_view> open_;  // tags are string literals of the caller
};

}  // namespace humanav::planner
