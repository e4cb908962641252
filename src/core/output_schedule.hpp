// When a run writes what. Profile records fall at fixed times, which the run lands on exactly: the listed
// output.times, every output.interval from t = 0, and always the end, merged where they coincide to within
// 1e-9 of the duration (so that decoded times stay unique). Samples (stations, envelope, particles) are due at
// 0, interval, 2 interval, ... and are taken at the first step end at or after each due time, so that asking for
// an output never changes the time steps, and hence the solution; the final state is always sampled.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace swesph {

class CheckpointWriter;
class CheckpointReader;

std::vector<double> record_times(const Scene& scene);

class SampleClock {
 public:
  // first_due: the index of the first due multiple (0: a sample at t = 0; 1: the first after one interval).
  explicit SampleClock(double interval_s, long long first_due = 0) : interval_s_(interval_s), next_(first_due) {}
  // Due at time_s: a sample time has been reached (to within the round-off of interval multiples).
  bool due(double time_s) const { return time_s >= next_s() - tolerance(); }
  // A sample taken at time_s: the next one is due at the first interval multiple after it (missed ones skipped).
  void take(double time_s);
  double next_s() const { return static_cast<double>(next_) * interval_s_; }
  double last_taken_s() const { return last_taken_s_; }
  bool taken_any() const { return taken_any_; }
  // For checkpoints (output/checkpoint_file.hpp), under prefix.
  void save(CheckpointWriter& checkpoint, const std::string& prefix) const;
  void restore(const CheckpointReader& checkpoint, const std::string& prefix);

 private:
  double tolerance() const { return 1e-9 * interval_s_; }
  double interval_s_;
  long long next_;
  double last_taken_s_ = 0.0;
  bool taken_any_ = false;
};

}  // namespace swesph
