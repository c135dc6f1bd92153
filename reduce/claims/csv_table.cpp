#include "reduce/claims/csv_table.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace orowan::reduce::claims {

namespace {

// Splits `text` from `position` into the fields of one record; stops after the record's line
// break (outside quotes). `line` counts the line breaks consumed.
std::vector<std::string> next_record(const std::string& text, std::size_t& position, long& line,
                                     const std::string& path) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  const long first_line = line;
  while (position < text.size()) {
    const char c = text[position++];
    if (quoted) {
      if (c == '"') {
        if (position < text.size() && text[position] == '"') {
          field += '"';
          ++position;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else if (c == '\n') {
      ++line;
      if (!field.empty() && field.back() == '\r') field.pop_back();
      fields.push_back(std::move(field));
      return fields;
    } else {
      field += c;
    }
  }
  if (quoted)
    throw CsvError(fmt::format("{}:{}: a quoted field is not closed before the end of the file",
                               path, first_line));
  if (!field.empty() && field.back() == '\r') field.pop_back();
  fields.push_back(std::move(field));
  return fields;
}

}  // namespace

std::vector<std::string> split_csv_record(const std::string& text) {
  std::size_t position = 0;
  long line = 1;
  return next_record(text, position, line, "<text>");
}

CsvTable read_csv(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw CsvError(fmt::format("{}: cannot be read", path));
  std::ostringstream buffer;
  buffer << stream.rdbuf();
  const std::string text = buffer.str();
  if (text.empty()) throw CsvError(fmt::format("{}:1: empty file: expected a header row", path));

  CsvTable table;
  std::size_t position = 0;
  long line = 1;
  table.header = next_record(text, position, line, path);
  while (position < text.size()) {
    const long record_line = line;
    std::vector<std::string> fields = next_record(text, position, line, path);
    if (fields.size() == 1 && fields[0].empty()) continue;  // a blank line (e.g. the last)
    if (fields.size() != table.header.size())
      throw CsvError(fmt::format(
          "{}:{}: {} fields, expected {} as in the header (a text field with an unquoted comma "
          "shifts every later column)",
          path, record_line, fields.size(), table.header.size()));
    table.rows.push_back(std::move(fields));
    table.row_lines.push_back(record_line);
  }
  return table;
}

}  // namespace orowan::reduce::claims
