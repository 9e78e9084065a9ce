// Line splitting and number parsing shared by the dataset and trajectory readers.
#include "io/text_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "hlsfusion/types.hpp"

namespace hf::io {

std::vector<TextLine> read_text_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  std::vector<TextLine> lines;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    if (size_t hash = text.find('#'); hash != std::string::npos) text.resize(hash);
    TextLine line;
    line.number = number;
    std::string field;
    for (char c : text) {
      if (c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\v' || c == '\f') {
        if (!field.empty()) line.fields.push_back(std::move(field));
        field.clear();
      } else {
        field += c;
      }
    }
    if (!field.empty()) line.fields.push_back(std::move(field));
    if (!line.fields.empty()) lines.push_back(std::move(line));
  }
  if (in.bad()) throw InputError(path + ": read error");
  return lines;
}

std::string where(const std::string& path, int line) { return path + ":" + std::to_string(line) + ": "; }

double parse_number(const std::string& field, const std::string& path, int line, const char* what) {
  const char* begin = field.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0') {
    throw InputError(where(path, line) + what + " '" + field + "' is not a number");
  }
  if (!std::isfinite(v)) {  // also overflow, which strtod returns as HUGE_VAL
    throw InputError(where(path, line) + what + " '" + field + "' is not finite");
  }
  return v;
}

}  // namespace hf::io
