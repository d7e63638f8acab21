#include "planner/Svg.h"

#include <cmath>
#include <cstdio>

#include "ir/Diagnostic.h"

namespace humanav::planner {

namespace {
// Plain ASCII without markup characters needs no escaping (nearly every number and class name).
bool plainText(std::string_view text) {
  for (char c : text) {
    auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte >= 0x7F || c == '&' || c == '<' || c == '>' || c == '"' || c == '\'') return false;
  }
  return true;
}

void appendEscaped(std::string& out, std::string_view text) {
  if (plainText(text))
    out += text;
  else
    out += xmlEscape(text);
}
}  // namespace

std::string xmlEscape(std::string_view text) {
  if (plainText(text)) return std::string(text);
  std::string safe = printable(text, /*keep_newlines=*/true);
  std::string out;
  out.reserve(safe.size());
  for (std::size_t i = 0; i < safe.size(); ++i) {
    char c = safe[i];
    // Bidirectional overrides and isolates (U+202A..U+202E, U+2066..U+2069) would reorder the text
    // shown around a user's name: written as visible escapes.
    if (c == '\xE2' && i + 2 < safe.size() &&
        ((safe[i + 1] == '\x80' && safe[i + 2] >= '\xAA' && safe[i + 2] <= '\xAE') ||
         (safe[i + 1] == '\x81' && safe[i + 2] >= '\xA6' && safe[i + 2] <= '\xA9'))) {
      static constexpr char kHex[] = "0123456789abcdef";
      for (int k = 0; k < 3; ++k) {
        auto byte = static_cast<unsigned char>(safe[i + static_cast<std::size_t>(k)]);
        out += "\\x";
        out += kHex[byte >> 4];
        out += kHex[byte & 15];
      }
      i += 2;
      continue;
    }
    // U+FFFE and U+FFFF are valid UTF-8 but no XML characters.
    if (c == '\xEF' && i + 2 < safe.size() && safe[i + 1] == '\xBF' &&
        (safe[i + 2] == '\xBE' || safe[i + 2] == '\xBF')) {
      out += safe[i + 2] == '\xBE' ? "\\xef\\xbf\\xbe" : "\\xef\\xbf\\xbf";
      i += 2;
      continue;
    }
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string svgNumber(double value) {
  if (!std::isfinite(value)) return "0";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  std::string text = buffer;
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  if (text == "-0") text = "0";
  return text;
}

SvgWriter::SvgWriter(double width, double height, std::string_view title, bool xml_declaration) {
  if (xml_declaration) out_ += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  open("svg", {{"xmlns", "http://www.w3.org/2000/svg"},
               {"version", "1.1"},
               {"width", svgNumber(width)},
               {"height", svgNumber(height)},
               {"viewBox", "0 0 " + svgNumber(width) + " " + svgNumber(height)},
               {"role", "img"}});
  out_ += "<title>" + xmlEscape(title) + "</title>\n";
}

void SvgWriter::start(std::string_view tag, SvgAttributes attributes) {
  out_.append(open_.size() * 2, ' ');
  out_ += '<';
  out_ += tag;
  for (const auto& [name, value] : attributes) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    appendEscaped(out_, value);
    out_ += '"';
  }
}

void SvgWriter::open(std::string_view tag, SvgAttributes attributes) {
  start(tag, attributes);
  out_ += ">\n";
  open_.push_back(tag);
}

void SvgWriter::close() {
  if (open_.empty()) return;
  std::string_view tag = open_.back();
  open_.pop_back();
  out_.append(open_.size() * 2, ' ');
  out_ += "</";
  out_ += tag;
  out_ += ">\n";
}

void SvgWriter::leaf(std::string_view tag, SvgAttributes attributes) {
  start(tag, attributes);
  out_ += "/>\n";
}

void SvgWriter::element(std::string_view tag, std::string_view content, SvgAttributes attributes) {
  start(tag, attributes);
  out_ += '>';
  appendEscaped(out_, content);
  out_ += "</";
  out_ += tag;
  out_ += ">\n";
}

std::string SvgWriter::finish() {
  while (!open_.empty()) close();
  return std::move(out_);
}

}  // namespace humanav::planner
