// Time series: interpolation, and the strict CSV reader. Order of checks, so that the first error reported is the
// most basic one: the file can be read, then the header (required columns present, once each), then each data line
// in file order (field count, numbers, finiteness, time order, value rule).
#include "scene/time_series.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "scene/case_file.hpp"
#include "scene/csv_line.hpp"
#include "scene/trim_blanks.hpp"

namespace swesph {

TimeSeries TimeSeries::constant(double value) { return TimeSeries({0.0}, {value}); }

TimeSeries::TimeSeries(std::vector<double> times_s, std::vector<double> values)
    : times_s_(std::move(times_s)), values_(std::move(values)) {
  if (times_s_.empty()) throw std::invalid_argument("TimeSeries: at least one sample is required");
  if (times_s_.size() != values_.size()) {
    throw std::invalid_argument(fmt::format("TimeSeries: {} times but {} values", times_s_.size(), values_.size()));
  }
  for (std::size_t i = 0; i < times_s_.size(); ++i) {
    if (!std::isfinite(times_s_[i]) || !std::isfinite(values_[i])) {
      throw std::invalid_argument(
          fmt::format("TimeSeries: sample {} ({} s, {}) is not finite", i, times_s_[i], values_[i]));
    }
    if (i > 0 && !(times_s_[i] > times_s_[i - 1])) {
      throw std::invalid_argument(fmt::format("TimeSeries: time {} s (sample {}) is not after the previous time {} s",
                                              times_s_[i], i, times_s_[i - 1]));
    }
  }
  constant_ = std::all_of(values_.begin(), values_.end(), [&](double v) { return v == values_.front(); });
}

double TimeSeries::at(double time_s) const {
  if (std::isnan(time_s)) return std::numeric_limits<double>::quiet_NaN();
  if (constant_ || time_s <= times_s_.front()) return values_.front();
  if (time_s >= times_s_.back()) return values_.back();
  // times_s_.front() < time_s < times_s_.back(): `upper` is the first sample after time_s, and it has a predecessor.
  const auto upper = std::upper_bound(times_s_.begin(), times_s_.end(), time_s);
  const auto i = static_cast<std::size_t>(upper - times_s_.begin());
  const double t0 = times_s_[i - 1];
  const double t1 = times_s_[i];
  const double fraction = (time_s - t0) / (t1 - t0);
  return values_[i - 1] + fraction * (values_[i] - values_[i - 1]);
}

bool TimeSeries::is_constant() const { return constant_; }

namespace {

constexpr std::string_view kTimeColumn = "time";

// " m" after a number, nothing for dimensionless values.
std::string unit_suffix(std::string_view unit) {
  return unit.empty() || unit == "-" ? std::string() : fmt::format(" {}", unit);
}

std::string describe_rule(const SeriesRule& rule) {
  std::vector<std::string> parts;
  if (rule.greater_than) parts.push_back(fmt::format("> {}{}", *rule.greater_than, unit_suffix(rule.unit)));
  if (rule.at_least) parts.push_back(fmt::format(">= {}{}", *rule.at_least, unit_suffix(rule.unit)));
  return fmt::format("{}", fmt::join(parts, " and "));
}

bool satisfies(const SeriesRule& rule, double value) {
  if (rule.greater_than && !(value > *rule.greater_than)) return false;
  if (rule.at_least && !(value >= *rule.at_least)) return false;
  return true;
}

class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(std::size_t line, const std::string& message) const {
    throw CaseError(fmt::format("{}:{}: {}", name_, line, message));
  }
  [[noreturn]] void fail(const std::string& message) const { throw CaseError(fmt::format("{}: {}", name_, message)); }

  // The field as a finite number; `column` names it in messages.
  double number(std::size_t line, std::string_view field, std::string_view column) const {
    if (field.empty()) fail(line, fmt::format("column '{}' is empty; allowed: a number", column));
    double value = 0.0;
    const char* const end = field.data() + field.size();
    const auto [stop, error] = std::from_chars(field.data(), end, value, std::chars_format::general);
    if (error == std::errc::result_out_of_range && stop == end) {
      fail(line, fmt::format("'{}' in column '{}' is out of the range of a double; allowed: magnitudes between "
                             "about 1e-308 and 1e308",
                             field, column));
    }
    if (error != std::errc() || stop != end) {
      fail(line, fmt::format("'{}' in column '{}' is not a number; allowed: a decimal number such as 4.42 or 1e-3",
                             field, column));
    }
    if (!std::isfinite(value)) {
      fail(line, fmt::format("'{}' in column '{}' is not finite; allowed: a finite decimal number such as 4.42 or 1e-3",
                             field, column));
    }
    return value;
  }

 private:
  std::string name_;
};

std::string read_text(const std::filesystem::path& file, const Reader& reader) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    reader.fail(
        fmt::format("cannot read: {}", std::filesystem::exists(file, error) ? "not a regular file" : "no such file"));
  }
  std::ifstream stream(file, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  if (!stream) reader.fail("cannot read");
  return text.str();
}

}  // namespace

TimeSeries load_time_series(const std::filesystem::path& file, std::string_view value_column, const SeriesRule& rule) {
  const Reader reader(file.string());
  const std::string text = read_text(file, reader);
  std::string_view rest = text;
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);  // UTF-8 byte-order mark, as spreadsheets write

  std::optional<std::size_t> time_index;
  std::optional<std::size_t> value_index;
  std::size_t field_count = 0;
  bool have_header = false;
  std::vector<double> times;
  std::vector<double> values;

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
      for (std::size_t i = 0; i < fields.size(); ++i) {
        for (auto [wanted, index] : {std::pair{kTimeColumn, &time_index}, std::pair{value_column, &value_index}}) {
          if (fields[i] != wanted) continue;
          if (*index && **index != i) {
            reader.fail(line_number, fmt::format("column '{}' appears twice in the header (fields {} and {}); "
                                                 "allowed: each column name once; rename or remove one of them",
                                                 wanted, **index + 1, i + 1));
          }
          *index = i;
        }
      }
      for (auto [wanted, index] : {std::pair{kTimeColumn, &time_index}, std::pair{value_column, &value_index}}) {
        if (!*index) {
          reader.fail(line_number, fmt::format("no column '{}'; columns found: {}; rename the column to '{}'", wanted,
                                               fmt::join(fields, ", "), wanted));
        }
      }
      continue;
    }

    if (fields.size() != field_count) {
      reader.fail(
          line_number,
          fmt::format("line has {} fields, the header has {}; allowed: one value per header column, comma-separated",
                      fields.size(), field_count));
    }
    const double time = reader.number(line_number, fields[*time_index], kTimeColumn);
    const double value = reader.number(line_number, fields[*value_index], value_column);
    if (!times.empty() && !(time > times.back())) {
      reader.fail(line_number, fmt::format("time {} s is not after the previous time {} s; allowed: strictly "
                                           "increasing times",
                                           time, times.back()));
    }
    if (!satisfies(rule, value)) {
      reader.fail(line_number,
                  fmt::format("{} {} is out of range; allowed: {}", value_column, value, describe_rule(rule)));
    }
    times.push_back(time);
    values.push_back(value);
  }

  if (!have_header) {
    reader.fail(
        fmt::format("no header and no data rows; expected a header line of column names such as "
                    "'{}, {}', then one line per sample",
                    kTimeColumn, value_column));
  }
  if (times.empty()) reader.fail("no data rows after the header");
  return TimeSeries(std::move(times), std::move(values));
}

}  // namespace swesph
