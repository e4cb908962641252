// Where a restarted run picks up an output file it had been writing: the records before its checkpoint stay, the
// next record goes at index `records`, and any the run wrote after the checkpoint (before it was killed) are
// written again, identically, since the run repeats itself bit for bit.
#pragma once
#include <cstddef>

#include "output/netcdf_file.hpp"

namespace swesph {

struct ResumePoint {
  std::size_t records = 0;   // records written before the checkpoint
  double last_time_s = 0.0;  // the time of the last of them (seconds since the scene start)
};

// The file must hold at least point.records records of its "time" variable, the last of them at last_time_s
// exactly: otherwise it is not the file the checkpoint's run wrote (OutputError naming the file and what differs).
void check_resume_point(const NetcdfFile& file, const ResumePoint& point);

}  // namespace swesph
