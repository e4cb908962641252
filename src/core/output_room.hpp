// Room for a run's files to grow. HDF5 leaves a netCDF-4 file unreadable when the disk fills (or the process's
// file size limit, ulimit -f, is reached) in the middle of a write, so a run looks ahead: before each record it
// asks whether the file system holding its files has room for kRecordsAhead more records of every file (each
// file's growth since the last record, the largest seen) and a checkpoint, and whether the largest file stays
// within the size limit; when not, it stops cleanly, as at a signal, with every file whole and a checkpoint to
// restart from once there is room.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace swesph {

class OutputRoom {
 public:
  static constexpr std::uintmax_t kRecordsAhead = 4;
  static constexpr std::uintmax_t kSlackBytes = 1u << 20;  // attributes, HDF5 metadata, the run summary

  explicit OutputRoom(std::vector<std::filesystem::path> files) : files_(std::move(files)) {}

  // What is short, as a sentence for the user, or nothing if there is room. checkpoint_bytes: the size of the
  // checkpoint the stop would write.
  std::optional<std::string> shortage(std::uintmax_t checkpoint_bytes);

 private:
  std::vector<std::filesystem::path> files_;
  std::vector<std::uintmax_t> last_size_;
  std::uintmax_t largest_growth_ = 0;  // of all files together between two checks
  std::uintmax_t largest_file_growth_ = 0;
};

}  // namespace swesph
