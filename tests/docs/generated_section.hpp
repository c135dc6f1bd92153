#pragma once
// The command line of a document section generated from a table of the code (the store's
// schema in docs/store.md, the reduced table's columns in docs/reduce.md): the section between
// two markers of the document is printed, checked or replaced, so the two cannot drift apart.
//
//   PROGRAM --print             the section, to stdout
//   PROGRAM --check FILE        exit 1 (and show the section) if the document's differs
//   PROGRAM --write FILE        replace the section in the document

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace orowan::testing {

struct GeneratedSection {
  std::string_view begin_marker;  // a line of the document, e.g. an HTML comment
  std::string_view end_marker;
  std::string_view source;  // what it is generated from, for the messages
  std::string body;         // the text between the markers, generated
};

inline std::string read_document(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The markers around the body.
inline std::string marked_text(const GeneratedSection& section) {
  return std::string(section.begin_marker) + "\n" + section.body + "\n" +
         std::string(section.end_marker);
}

inline int generated_section_main(int argc, char** argv, const GeneratedSection& section) {
  const std::string mode = argc > 1 ? argv[1] : "--print";
  const std::string expected = marked_text(section);
  if (mode == "--print") {
    std::cout << expected << "\n";
    return 0;
  }
  if (argc < 3 || (mode != "--check" && mode != "--write")) {
    std::cerr << "usage: " << argv[0] << " --print | --check FILE | --write FILE\n";
    return 2;
  }
  const std::string path = argv[2];
  std::string text = read_document(path);
  const std::size_t begin = text.find(section.begin_marker);
  const std::size_t end = text.find(section.end_marker);
  if (begin == std::string::npos || end == std::string::npos || end < begin) {
    std::cerr << path << ": no markers " << section.begin_marker << " ... " << section.end_marker
              << "\n";
    return 1;
  }
  const std::size_t stop = end + section.end_marker.size();
  if (mode == "--write") {
    text.replace(begin, stop - begin, expected);
    std::ofstream(path) << text;
    return 0;
  }
  if (text.compare(begin, stop - begin, expected) != 0) {
    std::cerr << path << " does not match " << section.source << "; regenerate it with\n  "
              << argv[0] << " --write " << path << "\nExpected:\n"
              << expected << "\n";
    return 1;
  }
  std::cout << path << ": the generated section matches " << section.source << "\n";
  return 0;
}

}  // namespace orowan::testing
