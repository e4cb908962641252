// A boundary value that varies in time: a constant, or a series of samples (a hydrograph, a stage record) read from
// a CSV file, linear between samples and held at the end values before the first and after the last sample.
// Reading is strict: every error is a CaseError "path:line: what is wrong; allowed: ...; fix".
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swesph {

class TimeSeries {
 public:
  // The same value at all times (one sample at t = 0).
  static TimeSeries constant(double value);

  // Samples (times_s[i], values[i]). Throws std::invalid_argument unless there is at least one sample, both vectors
  // have the same length, all entries are finite and the times are strictly increasing.
  TimeSeries(std::vector<double> times_s, std::vector<double> values);

  // The value at `time_s`: linear between the neighbouring samples, the first value at or before the first time,
  // the last value at or after the last time; exactly values[i] at times_s[i]. O(log n), no state, so safe to call
  // from several threads and in any order. NaN for a NaN time.
  double at(double time_s) const;

  // True when at() returns the same value for every time: a single sample, or all samples equal.
  bool is_constant() const;

  const std::vector<double>& times_s() const { return times_s_; }
  const std::vector<double>& values() const { return values_; }

 private:
  std::vector<double> times_s_;
  std::vector<double> values_;
  bool constant_ = false;
};

// Bounds the values of a series read from file must respect; unset bounds are not checked. `unit` is printed after
// numbers in messages ("> 0 m").
struct SeriesRule {
  std::optional<double> greater_than;
  std::optional<double> at_least;
  std::string unit;
};

// Reads a time series from a CSV file. Lines whose first non-blank character is '#' and blank lines are comments;
// the first other line is the header of comma-separated column names (spaces around names ignored). The column
// "time" holds the times in seconds, strictly increasing; the column `value_column` ("discharge", "depth",
// "velocity", ...) holds the values, which must satisfy `rule`. Other columns are allowed and ignored. Every data
// line must have as many fields as the header. Numbers are read strictly: the whole field, after trimming spaces,
// must be a decimal number such as 4.42, -2 or 1e-3, and finite. Windows line endings and a UTF-8 byte-order mark
// are tolerated. Errors throw CaseError (scene/case_file.hpp) "path:line: message", with `file` as given.
TimeSeries load_time_series(const std::filesystem::path& file, std::string_view value_column,
                            const SeriesRule& rule = {});

}  // namespace swesph
