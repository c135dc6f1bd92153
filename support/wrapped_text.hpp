#pragma once
// Text wrapped into lines of at most `width` columns between words, each line starting with
// `indent` (a word longer than a line gets a line of its own).

#include <sstream>
#include <string>
#include <vector>

namespace orowan::support {

// `words` are kept whole: one may hold spaces ("30 MB,") that never end a line.
inline std::vector<std::string> wrapped_lines(const std::vector<std::string>& words,
                                              std::size_t width, const std::string& indent) {
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& word : words) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += line.empty() ? indent + word : " " + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

inline std::vector<std::string> wrapped_lines(const std::string& text, std::size_t width,
                                              const std::string& indent) {
  std::vector<std::string> words;
  std::istringstream stream(text);
  for (std::string word; stream >> word;) words.push_back(word);
  return wrapped_lines(words, width, indent);
}

}  // namespace orowan::support
