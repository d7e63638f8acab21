// LLM reply extraction. Markdown is read line by line: fenced blocks (``` or ~~~, three or more,
// optionally with a language tag) are code; everything else is prose. A text is a reply when it has
// a fence (or its name says markdown); a reply without fences is its lines minus the prose lines,
// and the skipped lines are reported ([reply-unfenced]). See docs/cli.md, "LLM replies".
#include "frontend/Reply.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace humanav::frontend {

namespace {

struct Line {
  std::uint32_t begin = 0;  // offset of the first character
  std::uint32_t end = 0;    // offset of the '\n' (or the end of the text)
  std::uint32_t next = 0;   // offset of the next line
};

std::vector<Line> splitLines(std::string_view text) {
  std::vector<Line> lines;
  // A byte-order mark (a reply saved on Windows) is not part of the first line: "\xEF\xBB\xBF```asp"
  // opens a fence.
  std::uint32_t begin = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  while (begin < text.size()) {
    std::size_t newline = text.find('\n', begin);
    std::uint32_t end = newline == std::string_view::npos ? static_cast<std::uint32_t>(text.size())
                                                          : static_cast<std::uint32_t>(newline);
    lines.push_back({begin, end, newline == std::string_view::npos ? end : end + 1});
    begin = lines.back().next;
  }
  return lines;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string result(s);
  for (char& c : result) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return result;
}

// A fence line: up to three spaces, then three or more backticks or tildes. `length` and `marker`
// say which fence it is, `info` is the language tag (the first word after the fence).
struct Fence {
  char marker = 0;
  std::size_t length = 0;
  std::string info;
  bool bare = false;  // nothing but the fence on the line (a possible closing fence)
};

std::optional<Fence> fenceOf(std::string_view line) {
  std::size_t indent = 0;
  while (indent < line.size() && line[indent] == ' ' && indent < 3) ++indent;
  line.remove_prefix(indent);
  if (line.empty() || (line[0] != '`' && line[0] != '~')) return std::nullopt;
  Fence fence;
  fence.marker = line[0];
  while (fence.length < line.size() && line[fence.length] == fence.marker) ++fence.length;
  if (fence.length < 3) return std::nullopt;
  std::string_view rest = trim(line.substr(fence.length));
  // A backtick fence's info string may not contain backticks (that is inline code: ```a``` ).
  if (fence.marker == '`' && rest.find('`') != std::string_view::npos) return std::nullopt;
  fence.bare = rest.empty();
  std::size_t word_end = 0;
  while (word_end < rest.size() && !std::isspace(static_cast<unsigned char>(rest[word_end])) && rest[word_end] != '{')
    ++word_end;
  fence.info = lower(rest.substr(0, word_end));
  return fence;
}

// Tags under which models put ASP code.
bool isAspTag(std::string_view tag) {
  static constexpr std::array<std::string_view, 16> kTags = {
      "",      "asp", "prolog",  "pl",         "dlv",      "dlv2",       "clingo",    "gringo",
      "clasp", "lp",  "aspcore", "asp-core-2", "aspcore2", "answer-set", "answerset", "potassco"};
  return std::find(kTags.begin(), kTags.end(), tag) != kTags.end();
}

// Tags that are certainly not ASP (shell sessions, program output, other languages).
bool isForeignTag(std::string_view tag) {
  static constexpr std::array<std::string_view, 18> kTags = {
      "bash", "sh",   "shell", "console",    "zsh", "terminal",   "json",   "jsonl", "python",
      "py",   "yaml", "yml",   "javascript", "js",  "typescript", "output", "diff",  "html"};
  return std::find(kTags.begin(), kTags.end(), tag) != kTags.end();
}

// Removes a `%` comment and the contents of strings, so that words inside them do not count.
std::string codePart(std::string_view line) {
  std::string out;
  bool in_string = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (in_string) {
      if (c == '\\' && i + 1 < line.size())
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += ' ';
      continue;
    }
    if (c == '%') break;
    out += c;
  }
  return out;
}

// Prose: three words in a row separated by single spaces ("Here is the", "This program encodes"),
// on a line that is not a rule, a directive or a comment. ASP's own words (`not`, `v`) do not count.
bool isProseLine(std::string_view raw) {
  std::string_view trimmed = trim(raw);
  if (trimmed.empty() || trimmed[0] == '%' || trimmed[0] == '#') return false;
  std::string code = codePart(trimmed);
  if (code.find(":-") != std::string::npos || code.find(":~") != std::string::npos) return false;
  std::size_t run = 0;
  std::size_t depth = 0;
  std::size_t i = 0;
  while (i < code.size()) {
    if (!std::isalpha(static_cast<unsigned char>(code[i]))) {
      if (code[i] == '(' || code[i] == '{' || code[i] == '[') ++depth;
      if ((code[i] == ')' || code[i] == '}' || code[i] == ']') && depth > 0) --depth;
      if (code[i] != ' ') run = 0;  // an operator or bracket between words: not a sentence
      ++i;
      continue;
    }
    std::size_t start = i;
    while (i < code.size() && (std::isalnum(static_cast<unsigned char>(code[i])) || code[i] == '\'' || code[i] == ','))
      ++i;
    std::string_view word(code.data() + start, i - start);
    if (!word.empty() && word.back() == ',') word.remove_suffix(1);
    bool separated_by_space = i < code.size() && code[i] == ' ';
    bool asp_word = word == "not" || word == "v";
    bool glued = i < code.size() && (code[i] == '(' || code[i] == '_');
    if (asp_word || glued || depth > 0) {  // arguments "p(a, b, c)" are not a sentence
      run = 0;
    } else {
      ++run;
      if (run >= 3) return true;
    }
    if (!separated_by_space)
      run = 0;
    else
      ++i;
  }
  return false;
}

// Whether an untagged (or unknown-tagged) block holds code: not a shell session or solver output,
// and not prose only.
bool looksLikeCodeBlock(std::string_view text, const std::vector<Line>& lines, std::size_t first, std::size_t last) {
  static constexpr std::array<std::string_view, 7> kOutputStarts = {
      "$ ", "Answer:", "clingo version", "Solving...", "SATISFIABLE", "UNSATISFIABLE", "Reading from"};
  bool any_code = false;
  for (std::size_t i = first; i < last; ++i) {
    std::string_view line = trim(text.substr(lines[i].begin, lines[i].end - lines[i].begin));
    if (line.empty()) continue;
    for (std::string_view start : kOutputStarts)
      if (line.starts_with(start)) return false;
    if (!isProseLine(line)) any_code = true;
  }
  return any_code;
}

struct Block {
  std::uint32_t begin = 0;  // first content byte in the reply
  std::uint32_t end = 0;    // one past the last content byte (including the last newline)
};

struct Scan {
  std::vector<Block> blocks;
  std::size_t fences = 0;          // opening fences seen
  std::size_t skipped_blocks = 0;  // fenced blocks that were not ASP
  std::size_t empty_blocks = 0;    // fenced blocks with nothing but white space in them
};

Scan scanFences(std::string_view text) {
  Scan scan;
  std::vector<Line> lines = splitLines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::optional<Fence> open = fenceOf(text.substr(lines[i].begin, lines[i].end - lines[i].begin));
    if (!open) continue;
    ++scan.fences;
    std::size_t close = i + 1;
    for (; close < lines.size(); ++close) {
      std::optional<Fence> f = fenceOf(text.substr(lines[close].begin, lines[close].end - lines[close].begin));
      if (f && f->bare && f->marker == open->marker && f->length >= open->length) break;
    }
    // An unterminated fence runs to the end of the reply (models get cut off).
    std::size_t first = i + 1;
    std::size_t last = std::min(close, lines.size());
    bool take = (!open->info.empty() && isAspTag(open->info)) ||
                (!isForeignTag(open->info) && looksLikeCodeBlock(text, lines, first, last));
    bool empty = std::all_of(
        lines.begin() + static_cast<std::ptrdiff_t>(first), lines.begin() + static_cast<std::ptrdiff_t>(last),
        [&](const Line& line) { return trim(text.substr(line.begin, line.end - line.begin)).empty(); });
    if (empty) {
      ++scan.empty_blocks;
    } else if (take) {
      scan.blocks.push_back({lines[first].begin, lines[last - 1].next});
    } else {
      ++scan.skipped_blocks;
    }
    i = close;  // continue after the closing fence
  }
  return scan;
}

// A reply that is a JSON document ('{"constraints": ":- ..."}', what a model in JSON mode sends):
// it opens with '{' or '[' and a quoted key followed by ':'. An ASP choice never starts with a
// string ('{"a"}' is no atom), so a program is not taken for one.
bool looksLikeJson(std::string_view text) {
  std::string_view rest = trim(text);
  if (rest.empty() || (rest.front() != '{' && rest.front() != '[')) return false;
  rest.remove_prefix(1);
  while (!rest.empty() && (std::isspace(static_cast<unsigned char>(rest.front())) || rest.front() == '{'))
    rest.remove_prefix(1);
  if (rest.empty() || rest.front() != '"') return false;
  std::size_t close = rest.find('"', 1);
  if (close == std::string_view::npos) return false;
  std::string_view after = trim(rest.substr(close + 1));
  return !after.empty() && after.front() == ':';
}

}  // namespace

bool looksLikeReply(std::string_view text) {
  // A reply is marked by its fences. Prose alone does not make one: a program file with a line like
  // `fox jumps over.` is a program with a syntax error there, as clingo reports it, never a reply
  // whose "prose" is dropped. (Files named *.md, *.markdown or *.txt are replies by their name.)
  std::vector<Line> lines = splitLines(text);
  // Script bodies (#script ... #end.) and block comments (%* ... *%) are code, whatever they hold.
  bool in_script = false;
  bool in_block_comment = false;
  for (const Line& line : lines) {
    std::string_view content = text.substr(line.begin, line.end - line.begin);
    std::string_view trimmed = trim(content);
    if (in_script) {
      if (trimmed.find("#end") != std::string_view::npos) in_script = false;
      continue;
    }
    if (in_block_comment) {
      if (trimmed.find("*%") != std::string_view::npos) in_block_comment = false;
      continue;
    }
    if (trimmed.starts_with("#script")) {
      in_script = trimmed.find("#end") == std::string_view::npos;
      continue;
    }
    if (std::size_t open = trimmed.find("%*"); open != std::string_view::npos) {
      in_block_comment = trimmed.find("*%", open + 2) == std::string_view::npos;
      if (open == 0) continue;
    }
    if (fenceOf(content)) return true;
  }
  return false;
}

std::optional<FileId> extractReplyCode(FileId reply, SourceManager& sources, DiagnosticEngine& diagnostics) {
  std::string_view text = sources.text(reply);
  Scan scan = scanFences(text);
  std::vector<Block> blocks = scan.blocks;
  if (scan.fences == 0 && looksLikeJson(text)) {
    std::uint32_t first_line_end = static_cast<std::uint32_t>(std::min(text.size(), text.find('\n')));
    diagnostics
        .report(DiagId::NoCodeInReply, {reply, 0, first_line_end},
                "the reply is a JSON document, not ASP code; expected the program in a fenced block")
        .note(
            "ask for the program in a fenced block (```asp ... ```), or take it out of its JSON string "
            "(the '\\n' in it are line breaks)");
    return std::nullopt;
  }
  if (scan.fences == 0) {
    // A reply without fences (named *.md or read with --reply): every line is code except the
    // lines of prose (three words in a row). Those are skipped, and said so: nothing is dropped
    // silently, and a statement that reads like a sentence is one of the lines the warning names.
    std::vector<Line> lines = splitLines(text);
    std::optional<Block> current;
    std::vector<Line> skipped;
    // Script bodies (#script ... #end.) and block comments (%* ... *%) are code, whatever they hold.
    bool in_script = false;
    bool in_block_comment = false;
    for (const Line& line : lines) {
      std::string_view content = text.substr(line.begin, line.end - line.begin);
      std::string_view trimmed = trim(content);
      bool opaque = in_script || in_block_comment;
      if (in_script && trimmed.find("#end") != std::string_view::npos) in_script = false;
      if (in_block_comment && trimmed.find("*%") != std::string_view::npos) in_block_comment = false;
      if (!opaque && trimmed.starts_with("#script")) {
        in_script = trimmed.find("#end") == std::string_view::npos;
        opaque = true;
      }
      if (std::size_t open = trimmed.find("%*"); !opaque && open != std::string_view::npos) {
        in_block_comment = trimmed.find("*%", open + 2) == std::string_view::npos;
        opaque = open == 0;
      }
      if (opaque) {
        if (!current) current = Block{line.begin, line.next};
        current->end = line.next;
        continue;
      }
      if (trimmed.empty()) {
        if (current) current->end = line.next;
        continue;
      }
      // An HTML comment is invisible in the rendered reply: neither code nor prose.
      if (trimmed.starts_with("<!--") && trimmed.ends_with("-->")) {
        if (current) blocks.push_back(*current);
        current.reset();
        continue;
      }
      // Markup (`<details>`) is never ASP: skipped like prose.
      if (!isProseLine(content) && trimmed[0] != '<') {
        if (!current) current = Block{line.begin, line.next};
        current->end = line.next;
        continue;
      }
      skipped.push_back(line);
      if (current) blocks.push_back(*current);
      current.reset();
    }
    if (current) blocks.push_back(*current);
    if (!blocks.empty() && !skipped.empty()) {
      const Line& first = skipped.front();
      Diagnostic& d = diagnostics.report(
          DiagId::ReplyUnfenced, {reply, first.begin, first.end},
          fmt::format("the reply has no fenced code block: {} line(s) that read as prose were skipped, "
                      "the other lines are the program",
                      skipped.size()));
      constexpr std::size_t kNamed = 8;
      for (std::size_t i = 1; i < skipped.size() && i <= kNamed; ++i)
        d.note("skipped as prose", {reply, skipped[i].begin, skipped[i].end});
      d.note("put the program in a fenced block (```asp ... ```) so that no line is guessed");
    }
  }
  if (blocks.empty()) {
    std::uint32_t first_line_end = static_cast<std::uint32_t>(std::min(text.size(), text.find('\n')));
    Diagnostic& d =
        diagnostics.report(DiagId::NoCodeInReply, {reply, 0, first_line_end}, "the reply contains no ASP code");
    if (scan.skipped_blocks > 0)
      d.note(std::to_string(scan.skipped_blocks) +
             " fenced block(s) were skipped because they are not ASP (shell, output or another language)");
    if (scan.empty_blocks > 0)
      d.note(std::to_string(scan.empty_blocks) + " fenced block(s) are empty: put the program between the fences");
    if (scan.skipped_blocks == 0 && scan.empty_blocks == 0) d.note("put the program in a fenced block: ```asp ... ```");
    return std::nullopt;
  }
  std::string code;
  std::vector<Segment> segments;
  for (const Block& block : blocks) {
    if (!code.empty() && code.back() != '\n') code += '\n';
    segments.push_back({static_cast<std::uint32_t>(code.size()), block.begin, block.end - block.begin});
    code.append(text.substr(block.begin, block.end - block.begin));
  }
  std::string name = sources.buffer(reply).name;
  return sources.addExtracted(reply, std::move(name), std::move(code), std::move(segments));
}

}  // namespace humanav::frontend
