// Room for a run's files to grow. HDF5 leaves a netCDF-4 file unreadable when the disk fills (or the process's
// file size limit, ulimit -f, is reached) in the middle of a write, so a run looks ahead: before it writes, it
// asks whether the file system holding its files has room for kRecordsAhead more records of every file (the
// largest growth between two looks, and never less than the caller's estimate of a record) and a checkpoint, and
// whether the largest file stays within the size limit; when not, it stops cleanly, as at a signal, with every
// file whole and a checkpoint to restart from once there is room.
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

  // record_bytes: what one record of every file may add, before any has been measured.
  OutputRoom(std::vector<std::filesystem::path> files, std::uintmax_t record_bytes)
      : files_(std::move(files)), largest_growth_(record_bytes), largest_file_growth_(record_bytes) {}

  // What is short, as a sentence for the user, or nothing if there is room. checkpoint_bytes: the size of the
  // checkpoint the stop would write.
  std::optional<std::string> shortage(std::uintmax_t checkpoint_bytes);

 private:
  std::vector<std::filesystem::path> files_;
  std::vector<std::uintmax_t> last_size_;
  std::uintmax_t largest_growth_;  // of all files together between two looks
  std::uintmax_t largest_file_growth_;
};

}  // namespace swesph
