// The strict numeric CSV reader (csv_table.hpp). Checks in the order of time_series.cpp: the file can be read, the
// header (each wanted column present, once), then each data line (field count, numbers, finiteness).
#include "scene/csv_table.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>

#include "scene/case_file.hpp"
#include "scene/csv_line.hpp"
#include "scene/trim_blanks.hpp"

namespace swesph {

void CsvTable::fail(std::size_t row, const std::string& message) const {
  throw CaseError(fmt::format("{}:{}: {}", file_name, line.at(row), message));
}

CsvTable load_csv_table(const std::filesystem::path& file, const std::vector<std::string_view>& columns) {
  CsvTable table;
  table.file_name = file.string();
  table.column.resize(columns.size());
  const auto fail_file = [&](const std::string& message) {
    throw CaseError(fmt::format("{}: {}", table.file_name, message));
  };
  const auto fail_line = [&](std::size_t line, const std::string& message) {
    throw CaseError(fmt::format("{}:{}: {}", table.file_name, line, message));
  };
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    fail_file(
        fmt::format("cannot read: {}", std::filesystem::exists(file, error) ? "not a regular file" : "no such file"));
  }
  std::ifstream stream(file, std::ios::binary);
  std::ostringstream buffer;
  buffer << stream.rdbuf();
  if (!stream) fail_file("cannot read");
  const std::string text = buffer.str();
  std::string_view rest = text;
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);

  std::vector<std::optional<std::size_t>> index(columns.size());
  std::size_t field_count = 0;
  bool have_header = false;
  for (std::size_t line_number = 1; !rest.empty(); ++line_number) {
    const auto newline = rest.find('\n');
    std::string_view line = rest.substr(0, newline);
    rest.remove_prefix(newline == std::string_view::npos ? rest.size() : newline + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string_view content = trim_blanks(line);
    if (content.empty() || content.front() == '#') continue;
    const std::vector<std::string_view> fields = split_csv_line(line);
    if (!have_header) {
      have_header = true;
      field_count = fields.size();
      for (std::size_t c = 0; c < columns.size(); ++c) {
        for (std::size_t i = 0; i < fields.size(); ++i) {
          if (fields[i] != columns[c]) continue;
          if (index[c]) {
            fail_line(line_number, fmt::format("column '{}' appears twice in the header (fields {} and {}); allowed: "
                                               "each column name once; rename or remove one of them",
                                               columns[c], *index[c] + 1, i + 1));
          }
          index[c] = i;
        }
        if (!index[c]) {
          fail_line(line_number, fmt::format("no column '{}'; columns found: {}; the table needs the columns {}",
                                             columns[c], fmt::join(fields, ", "), fmt::join(columns, ", ")));
        }
      }
      continue;
    }
    if (fields.size() != field_count) {
      fail_line(line_number, fmt::format("line has {} fields, the header has {}; allowed: one value per header "
                                         "column, comma-separated",
                                         fields.size(), field_count));
    }
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string_view field = fields[*index[c]];
      if (field.empty()) fail_line(line_number, fmt::format("column '{}' is empty; allowed: a number", columns[c]));
      double value = 0.0;
      const char* const end = field.data() + field.size();
      const auto [stop, code] = std::from_chars(field.data(), end, value, std::chars_format::general);
      // The same words as the time-series reader (time_series.cpp): text is "not a number", nan and inf "not
      // finite".
      if (code == std::errc::result_out_of_range && stop == end) {
        fail_line(line_number, fmt::format("'{}' in column '{}' is out of the range of a double; allowed: magnitudes "
                                           "between about 1e-308 and 1e308",
                                           field, columns[c]));
      }
      if (code != std::errc() || stop != end) {
        fail_line(line_number, fmt::format("'{}' in column '{}' is not a number; allowed: a decimal number such as "
                                           "4.42 or 1e-3",
                                           field, columns[c]));
      }
      if (!std::isfinite(value)) {
        fail_line(line_number, fmt::format("'{}' in column '{}' is not finite; allowed: a finite decimal number "
                                           "such as 4.42 or 1e-3",
                                           field, columns[c]));
      }
      table.column[c].push_back(value);
    }
    table.line.push_back(line_number);
  }
  if (!have_header) {
    fail_file(
        fmt::format("no header and no data rows; expected a header line of column names ({}), then one line "
                    "per row",
                    fmt::join(columns, ", ")));
  }
  if (table.rows() == 0) fail_file("no data rows after the header");
  return table;
}

}  // namespace swesph
