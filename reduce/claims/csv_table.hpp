#pragma once
// Reading a CSV file (RFC 4180: comma separated, fields optionally in double quotes, "" for a
// quote inside one) into a header and rows of text fields. Every row must have as many fields
// as the header: a row that does not (e.g. an unquoted comma inside a text field, which shifts
// every later column) is an error naming the file, the line and both counts, never read.

#include <stdexcept>
#include <string>
#include <vector>

namespace orowan::reduce::claims {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<long> row_lines;  // the line of the file each row starts on (1-based)
};

class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws CsvError ("<path>:<line>: ...") for an unreadable file, an unterminated quote, an
// empty file or a row whose field count differs from the header's.
CsvTable read_csv(const std::string& path);

// The fields of one CSV record from `text` (no line break outside quotes); for tests.
std::vector<std::string> split_csv_record(const std::string& text);

}  // namespace orowan::reduce::claims
