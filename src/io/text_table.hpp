#pragma once
// Private to src/io: the whitespace-separated text files datasets come with (depth.txt,
// associations.txt, groundtruth.txt, pose and intrinsics files), split into numbered lines.
#include <string>
#include <vector>

namespace hf::io {

struct TextLine {
  int number = 0;                   ///< 1-based line number in the file
  std::vector<std::string> fields;  ///< never empty
};

/// Non-empty, non-comment lines of `path`. '#' starts a comment; commas and tabs separate fields
/// like spaces (TUM's associate.py accepts both). Throws InputError when the file cannot be read.
std::vector<TextLine> read_text_table(const std::string& path);

/// `field` as a finite double; otherwise InputError "PATH:LINE: <what> 'field' is not a number".
double parse_number(const std::string& field, const std::string& path, int line, const char* what);

/// "PATH:LINE: " for messages.
std::string where(const std::string& path, int line);

}  // namespace hf::io
