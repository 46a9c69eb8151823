#include "draw_scan.hpp"

#include <cctype>
#include <cstddef>

namespace msh::build_rules {
namespace {

bool ident_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
}
bool ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

/// Blanks [from, to) except newlines.
void blank(std::string& s, std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to && i < s.size(); ++i) {
    if (s[i] != '\n') s[i] = ' ';
  }
}

/// Length of a raw string literal starting at the `"` after R, or 0 when it is not one.
std::size_t raw_literal_end(const std::string& s, std::size_t quote) {
  const std::size_t open = s.find('(', quote);
  if (open == std::string::npos || open - quote > 17) return 0;
  const std::string close = ")" + s.substr(quote + 1, open - quote - 1) + "\"";
  const std::size_t end = s.find(close, open);
  return end == std::string::npos ? s.size() : end + close.size();
}

bool is_rng_name(std::string_view id) {
  if (id.empty() || std::isupper(static_cast<unsigned char>(id[0])) != 0) return false;
  std::string lower(id);
  for (char& c : lower)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower.find("rng") != std::string::npos;
}

class Scanner {
 public:
  explicit Scanner(std::string text) : s_(std::move(text)) {}

  std::vector<DrawFinding> run() {
    std::size_t i = 0;
    while (i < s_.size()) {
      const char c = s_[i];
      if (c == '\n') ++line_;
      if (ident_start(c) && (i == 0 || !ident_char(s_[i - 1]))) {
        i = identifier(i);
        continue;
      }
      ++i;
      if (c == ';' || c == '{' || c == '}') {
        end_statement();
        continue;
      }
      if (c == '(') ++depth_;
      append(c);
      if (c == ')') {
        --depth_;
        if (!headers_.empty() && headers_.back() == depth_) {
          headers_.pop_back();
          end_statement();
        }
      }
    }
    end_statement();
    return std::move(found_);
  }

 private:
  std::size_t skip_space(std::size_t i) const {
    while (i < s_.size() && std::isspace(static_cast<unsigned char>(s_[i])) != 0)
      ++i;
    return i;
  }
  std::size_t skip_space_back(std::size_t i) const {  // index of the previous non-space, or npos
    while (i > 0) {
      --i;
      if (std::isspace(static_cast<unsigned char>(s_[i])) == 0) return i;
    }
    return std::string::npos;
  }
  std::size_t ident_end(std::size_t i) const {
    while (i < s_.size() && ident_char(s_[i]))
      ++i;
    return i;
  }

  /// Handles the identifier at i; returns the index after it.
  std::size_t identifier(std::size_t i) {
    const std::size_t end = ident_end(i);
    const std::string_view id(s_.data() + i, end - i);
    if (id == "if" || id == "while" || id == "for" || id == "switch") {
      const std::size_t j = skip_space(end);
      if (j < s_.size() && s_[j] == '(') headers_.push_back(depth_);
    } else if (is_rng_name(id) && (member_call_follows(end) || passed_whole(i, end))) {
      if (draws_ == 0) first_line_ = line_;
      ++draws_;
    }
    for (std::size_t k = i; k < end; ++k)
      append(s_[k]);
    return end;
  }

  /// `.name(` or `->name(`, through a chain of members (`rngs.terrain.uniform(`).
  bool member_call_follows(std::size_t j) const {
    for (;;) {
      j = skip_space(j);
      if (j < s_.size() && s_[j] == '.') {
        j += 1;
      } else if (j + 1 < s_.size() && s_[j] == '-' && s_[j + 1] == '>') {
        j += 2;
      } else {
        return false;
      }
      j = skip_space(j);
      if (j >= s_.size() || !ident_start(s_[j])) return false;
      j = skip_space(ident_end(j));
      if (j < s_.size() && s_[j] == '(') return true;
    }
  }

  /// The name is a whole call argument: `(` or `,` before (through `*` / `&`), `,` or `)` after.
  bool passed_whole(std::size_t begin, std::size_t end) const {
    std::size_t b = skip_space_back(begin);
    while (b != std::string::npos && (s_[b] == '*' || s_[b] == '&'))
      b = skip_space_back(b);
    if (b == std::string::npos || (s_[b] != '(' && s_[b] != ',')) return false;
    const std::size_t a = skip_space(end);
    return a < s_.size() && (s_[a] == ',' || s_[a] == ')');
  }

  void append(char c) {
    const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
    if (space) {
      if (!stmt_.empty() && stmt_.back() != ' ') stmt_ += ' ';
    } else {
      stmt_ += c;
    }
  }

  void end_statement() {
    if (draws_ > 1) found_.push_back({first_line_, draws_, stmt_});
    draws_ = 0;
    stmt_.clear();
  }

  std::string s_;
  int line_ = 1;
  int depth_ = 0;
  std::vector<int> headers_;  // paren depths at which a control header's `(` opened
  int draws_ = 0;
  int first_line_ = 0;
  std::string stmt_;
  std::vector<DrawFinding> found_;
};

}  // namespace

std::string blank_comments_and_literals(std::string_view src) {
  std::string s(src);
  std::size_t i = 0;
  while (i < s.size()) {
    if (s.compare(i, 2, "//") == 0) {
      const std::size_t end = s.find('\n', i);
      blank(s, i, end);
      i = end == std::string::npos ? s.size() : end;
    } else if (s.compare(i, 2, "/*") == 0) {
      const std::size_t end = s.find("*/", i + 2);
      const std::size_t stop = end == std::string::npos ? s.size() : end + 2;
      blank(s, i, stop);
      i = stop;
    } else if (s[i] == '"' && i > 0 && s[i - 1] == 'R' && (i < 2 || !ident_char(s[i - 2]))) {
      const std::size_t end = raw_literal_end(s, i);
      if (end == 0) {
        ++i;
        continue;
      }
      blank(s, i + 1, end - 1);
      i = end;
    } else if (s[i] == '"' ||
               (s[i] == '\'' && (i == 0 || !std::isxdigit(static_cast<unsigned char>(s[i - 1]))))) {
      // (a ' after a hex digit is a digit separator: 1'000'000)
      const char q = s[i];
      std::size_t j = i + 1;
      while (j < s.size() && s[j] != q && s[j] != '\n')
        j += s[j] == '\\' ? 2 : 1;
      blank(s, i + 1, j);
      i = j + 1;
    } else {
      ++i;
    }
  }
  return s;
}

std::vector<DrawFinding> find_multi_draw_statements(std::string_view src) {
  return Scanner(blank_comments_and_literals(src)).run();
}

}  // namespace msh::build_rules
