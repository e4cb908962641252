// A checkpoint: everything a run needs to go on exactly as if it had never stopped, as named entries (numbers,
// integers, arrays of doubles, text) in one netCDF-4 file that ncdump can show:
//   an array   -> a double variable over its own unlimited dimension (so an empty array is an empty variable)
//   a number   -> a scalar double variable;  an integer -> a scalar int64 variable;  text -> a global attribute
// Doubles are stored as doubles, so every value comes back with the same bits. Names are dotted paths
// ("particles.position_m", "transport.ledger.dye.inflow"); each part of the program writes and reads its own.
// The file is written whole to "<path>.partial" and renamed onto path: a run killed while writing one leaves the
// previous checkpoint as it was.
#pragma once
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "output/netcdf_file.hpp"

namespace swesph {

// A checkpoint that cannot be used: not a checkpoint, from another case, or missing an entry. The message names
// the file and the entry.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CheckpointWriter {
 public:
  void put(const std::string& name, double value) { entries_[name] = value; }
  void put_integer(const std::string& name, long long value) { entries_[name] = value; }
  void put(const std::string& name, std::span<const double> values) {
    entries_[name] = std::vector<double>(values.begin(), values.end());
  }
  void put_text(const std::string& name, std::string text) { entries_[name] = Text{std::move(text)}; }

  // Writes every entry to path (atomically, see above). Throws OutputError naming the file.
  void write(const std::filesystem::path& path) const;

 private:
  struct Text {
    std::string value;
  };
  std::map<std::string, std::variant<double, long long, std::vector<double>, Text>> entries_;
};

class CheckpointReader {
 public:
  // Opens and reads the whole file. Throws CheckpointError if it is not a swesph checkpoint.
  explicit CheckpointReader(const std::filesystem::path& path);

  // Each throws CheckpointError naming the file and the entry if it is absent or of another kind.
  double number(const std::string& name) const;
  long long integer(const std::string& name) const;
  const std::vector<double>& array(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  bool has(const std::string& name) const;
  // The names of the arrays that start with prefix, prefix removed (e.g. the particle columns).
  std::vector<std::string> arrays_under(const std::string& prefix) const;

  const std::filesystem::path& path() const { return path_; }

 private:
  [[noreturn]] void missing(const std::string& name, const char* kind) const;

  std::filesystem::path path_;
  std::map<std::string, double> numbers_;
  std::map<std::string, long long> integers_;
  std::map<std::string, std::vector<double>> arrays_;
  std::map<std::string, std::string> texts_;
};

}  // namespace swesph
