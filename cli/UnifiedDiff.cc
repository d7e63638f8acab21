#include "cli/UnifiedDiff.h"

#include <vector>

#include "ir/Split.h"

namespace humanav::cli {

namespace {

// The lines without their '\n'; a final '\n' ends the last line and starts no empty one.
std::vector<std::string_view> splitLines(std::string_view text) {
  if (text.empty()) return {};
  if (text.back() == '\n') text.remove_suffix(1);
  return ir::split(text, '\n');
}

struct Edit {
  char op;  // ' ', '-', '+'
  std::string_view line;
};

// Line edits by longest common subsequence (inputs of `fix` are small; above a size bound the
// whole text is one replacement, which is still a correct diff).
std::vector<Edit> editScript(const std::vector<std::string_view>& a, const std::vector<std::string_view>& b) {
  std::vector<Edit> edits;
  std::size_t n = a.size(), m = b.size();
  if (n * m > 16'000'000) {
    for (auto line : a) edits.push_back({'-', line});
    for (auto line : b) edits.push_back({'+', line});
    return edits;
  }
  std::vector<std::vector<std::uint32_t>> lcs(n + 1, std::vector<std::uint32_t>(m + 1, 0));
  for (std::size_t i = n; i-- > 0;)
    for (std::size_t j = m; j-- > 0;)
      lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  std::size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && a[i] == b[j]) {
      edits.push_back({' ', a[i]});
      ++i, ++j;
    } else if (j < m && (i == n || lcs[i][j + 1] >= lcs[i + 1][j])) {
      edits.push_back({'+', b[j++]});
    } else {
      edits.push_back({'-', a[i++]});
    }
  }
  return edits;
}

}  // namespace

std::string unifiedDiff(std::string_view before, std::string_view after, const std::string& before_name,
                        const std::string& after_name) {
  if (before == after) return {};
  auto a = splitLines(before);
  auto b = splitLines(after);
  std::vector<Edit> edits = editScript(a, b);
  constexpr std::size_t kContext = 3;
  std::string out = "--- " + before_name + "\n+++ " + after_name + "\n";
  std::size_t k = 0;
  while (k < edits.size()) {
    // Find the next change.
    std::size_t first = k;
    while (first < edits.size() && edits[first].op == ' ') ++first;
    if (first == edits.size()) break;
    std::size_t start = first >= kContext ? first - kContext : 0;
    // Extend the hunk while changes are within 2*context lines of each other.
    std::size_t end = first;
    std::size_t last_change = first;
    while (end < edits.size()) {
      if (edits[end].op != ' ')
        last_change = end;
      else if (end - last_change > 2 * kContext)
        break;
      ++end;
    }
    end = std::min(edits.size(), last_change + kContext + 1);
    // Line numbers of the hunk in both texts.
    std::size_t a_line = 1, b_line = 1;
    for (std::size_t e = 0; e < start; ++e) {
      if (edits[e].op != '+') ++a_line;
      if (edits[e].op != '-') ++b_line;
    }
    std::size_t a_count = 0, b_count = 0;
    for (std::size_t e = start; e < end; ++e) {
      if (edits[e].op != '+') ++a_count;
      if (edits[e].op != '-') ++b_count;
    }
    out += "@@ -" + std::to_string(a_count ? a_line : a_line - 1) + "," + std::to_string(a_count) + " +" +
           std::to_string(b_count ? b_line : b_line - 1) + "," + std::to_string(b_count) + " @@\n";
    for (std::size_t e = start; e < end; ++e) {
      out += edits[e].op;
      out += edits[e].line;
      out += "\n";
    }
    k = end;
  }
  return out;
}

}  // namespace humanav::cli
