#pragma once
// A mechanical check of the HLS coding rules (issue 3, ARCHITECTURE.md "HLS kernel") on a source
// file's text: what synthesis needs and what we promise of every file in src/hw (except the
// C-simulation library) and every src/kernels/*/*_hw.hpp and *_top.{hpp,cpp}. Not a C++ parser: it works on the text
// with comments and string literals blanked out, which is enough for code written in our style.
//
// Rules:
//  1. no dynamic memory, STL, Eigen, exceptions or std:: (forbidden tokens);
//  2. every for/while loop has a label on the line before it and a LOOP_TRIPCOUNT pragma in its body;
//  3. every innermost loop is pipelined or unrolled (itself or by an enclosing PIPELINE), and a
//     PIPELINE asks for II=1 unless the pragma line says why not (a trailing comment);
//  4. every `#pragma HLS` line sits between `// clang-format off` and `// clang-format on`;
//  5. no function calls itself (direct recursion).
#include <cctype>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace hf::test {

struct HlsViolation {
  int line = 0;  ///< 1-based
  std::string rule;
};

namespace hls_rules_detail {

/// The text with comments and string/char literals replaced by spaces (newlines kept).
inline std::string blank_comments(const std::string& s) {
  std::string o = s;
  size_t i = 0;
  while (i < o.size()) {
    if (o.compare(i, 2, "//") == 0) {
      while (i < o.size() && o[i] != '\n') o[i++] = ' ';
    } else if (o.compare(i, 2, "/*") == 0) {
      while (i < o.size() && o.compare(i, 2, "*/") != 0) {
        if (o[i] != '\n') o[i] = ' ';
        ++i;
      }
      if (i < o.size()) o[i] = o[i + 1] = ' ', i += 2;
    } else if (o[i] == '"' || o[i] == '\'') {
      const char q = o[i++];
      while (i < o.size() && o[i] != q && o[i] != '\n') {
        if (o[i] == '\\') o[i++] = ' ';
        if (i < o.size()) o[i++] = ' ';
      }
      ++i;
    } else {
      ++i;
    }
  }
  return o;
}

inline int line_of(const std::string& s, size_t pos) {
  int n = 1;
  for (size_t i = 0; i < pos && i < s.size(); ++i) n += s[i] == '\n';
  return n;
}

inline std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

inline bool is_ident(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

/// Position just past the bracket matching the one at `open` (s[open] is '(' or '{').
inline size_t match(const std::string& s, size_t open) {
  const char o = s[open], c = o == '(' ? ')' : '}';
  int depth = 0;
  for (size_t i = open; i < s.size(); ++i) {
    if (s[i] == o) ++depth;
    if (s[i] == c && --depth == 0) return i + 1;
  }
  return s.size();
}

struct Loop {
  size_t start, body_begin, body_end;  ///< keyword position; body range
  int line;
};

/// for/while loops (a `while` right after a `}` ends a do-loop and is skipped with its `do`).
inline std::vector<Loop> find_loops(const std::string& code) {
  std::vector<Loop> loops;
  static const std::regex kw(R"(\b(for|while)\s*\()");
  for (auto it = std::sregex_iterator(code.begin(), code.end(), kw); it != std::sregex_iterator(); ++it) {
    const size_t pos = static_cast<size_t>(it->position(0));
    size_t back = pos;
    while (back > 0 && std::isspace(static_cast<unsigned char>(code[back - 1]))) --back;
    if ((*it)[1] == "while" && back > 0 && code[back - 1] == '}') continue;  // do { } while (...)
    const size_t paren = code.find('(', pos);
    size_t after = match(code, paren);
    while (after < code.size() && std::isspace(static_cast<unsigned char>(code[after]))) ++after;
    Loop l{pos, after, after, line_of(code, pos)};
    if (after < code.size() && code[after] == '{') l.body_end = match(code, after);
    else l.body_end = code.find(';', after) + 1;
    loops.push_back(l);
  }
  return loops;
}

}  // namespace hls_rules_detail

/// The rule violations in one source text (empty: it follows the rules).
inline std::vector<HlsViolation> check_hls_rules(const std::string& text) {
  using namespace hls_rules_detail;
  std::vector<HlsViolation> out;
  const std::string code = blank_comments(text);
  const std::vector<std::string> raw = lines_of(text), lines = lines_of(code);

  // 1. forbidden tokens
  static const std::vector<std::pair<std::regex, std::string>> forbidden = {
      {std::regex(R"(\bstd::)"), "std:: in synthesizable code"},
      {std::regex(R"(\bnew\b)"), "dynamic memory (new)"},
      {std::regex(R"(\bdelete\b)"), "dynamic memory (delete)"},
      {std::regex(R"(\b(malloc|calloc|realloc|free)\s*\()"), "dynamic memory (malloc/free)"},
      {std::regex(R"(\b(throw|try|catch)\b)"), "exceptions"},
      {std::regex(R"(Eigen)"), "Eigen"},
      {std::regex(R"(#\s*include\s*<(vector|map|set|list|deque|string|array|memory|unordered_map|functional)>)"),
       "STL container header"},
  };
  for (size_t i = 0; i < lines.size(); ++i) {
    // an #include's <...> is not a string literal, so it survives blanking
    for (const auto& [re, what] : forbidden)
      if (std::regex_search(lines[i], re)) out.push_back({static_cast<int>(i + 1), what});
  }

  // 4. pragmas inside clang-format off regions (read on the raw text: the markers are comments)
  bool off = false;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (raw[i].find("clang-format off") != std::string::npos) off = true;
    if (raw[i].find("clang-format on") != std::string::npos) off = false;
    if (raw[i].find("#pragma HLS") != std::string::npos && !off)
      out.push_back({static_cast<int>(i + 1), "#pragma HLS outside // clang-format off/on"});
  }

  // 2. and 3. loops
  static const std::regex label(R"(^\s*[A-Za-z_]\w*\s*:\s*$)");
  const std::vector<Loop> loops = find_loops(code);
  auto pragma_in = [&](const Loop& l, const char* what) {
    // pragmas of this loop's own body: those before its first nested loop
    size_t end = l.body_end;
    for (const Loop& m : loops)
      if (m.start > l.body_begin && m.start < end) end = m.start;
    return code.substr(l.body_begin, end - l.body_begin).find(std::string("#pragma HLS ") + what) != std::string::npos;
  };
  for (const Loop& l : loops) {
    int prev = l.line - 2;  // 0-based index of the line before
    while (prev >= 0 && lines[prev].find_first_not_of(" \t") == std::string::npos) --prev;
    if (prev < 0 || !std::regex_match(lines[prev], label))
      out.push_back({l.line, "loop without a label on the line before it"});
    if (!pragma_in(l, "LOOP_TRIPCOUNT")) out.push_back({l.line, "loop without #pragma HLS LOOP_TRIPCOUNT"});
    bool innermost = true;
    for (const Loop& m : loops)
      if (m.start > l.body_begin && m.start < l.body_end) innermost = false;
    if (innermost) {
      bool covered = pragma_in(l, "PIPELINE") || pragma_in(l, "UNROLL");
      for (const Loop& m : loops)
        if (m.start < l.start && l.start < m.body_end && pragma_in(m, "PIPELINE")) covered = true;
      if (!covered) out.push_back({l.line, "innermost loop neither pipelined nor unrolled"});
    }
  }
  for (size_t i = 0; i < raw.size(); ++i) {
    const std::string& r = raw[i];
    const size_t p = r.find("#pragma HLS PIPELINE");
    if (p == std::string::npos) continue;
    const bool ii1 = std::regex_search(r, std::regex(R"(II\s*=\s*1\b)"));
    const bool off_pipeline = r.find("off") != std::string::npos && r.find("off", p) < r.find("//", p);
    if (!ii1 && !off_pipeline && r.find("//", p) == std::string::npos)
      out.push_back({static_cast<int>(i + 1), "PIPELINE without II=1 and without a comment saying why"});
  }

  // 5. direct recursion: a function definition whose body calls its own name
  static const std::regex def(R"(\b([A-Za-z_]\w*)\s*\()");
  static const std::set<std::string> keywords = {"if", "for", "while", "switch", "return", "sizeof", "catch",
                                                 "static_assert", "decltype", "alignof", "defined"};
  for (auto it = std::sregex_iterator(code.begin(), code.end(), def); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1];
    if (keywords.count(name)) continue;
    const size_t paren = static_cast<size_t>(it->position(0)) + it->length(0) - 1;
    size_t after = match(code, paren);
    // skip cv-qualifiers, noexcept, -> return types, member-initialiser lists are not followed
    static const std::regex tail(R"(^\s*(const\s*)?(noexcept\s*)?\{)");
    std::smatch m;
    const std::string rest = code.substr(after, 64);
    if (!std::regex_search(rest, m, tail)) continue;
    const size_t brace = after + static_cast<size_t>(m.length(0)) - 1;
    const size_t body_end = match(code, brace);
    const std::string body = code.substr(brace + 1, body_end - brace - 2);
    if (std::regex_search(body, std::regex("\\b" + name + "\\s*\\(")))
      out.push_back({line_of(code, static_cast<size_t>(it->position(0))), "function '" + name + "' calls itself"});
  }
  return out;
}

}  // namespace hf::test
