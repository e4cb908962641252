// Steady state, tested on the output grid. Particles keep moving through a steady flow, so single snapshots
// flicker at the particle-passage scale; means over a window do not. Every window of length T the means of
// depth d_k and discharge Q_k at each of the K grid points are compared with the previous window's:
//   depth residual     = sqrt( (1/K) sum_k (<d_k>_w - <d_k>_(w-1))^2 ) / max_k <d_k>_w
//   discharge residual = sqrt( (1/K) sum_k (<Q_k>_w - <Q_k>_(w-1))^2 ) / max_k |<Q_k>_w|
// and the flow is steady when both have stayed below the case's tolerance (steady.window, steady.tolerance) for
// kQuietWindows comparisons in a row. RMS, not max: a grid point on a bed step sees particles cross the
// discontinuity and flickers more than the flow drifts; several windows in a row, because an RMS over the whole
// grid dilutes a jump that is still creeping, and one quiet window can come by chance.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "output/profile_interpolation.hpp"
#include "scene/scene.hpp"

namespace swesph {

class CheckpointWriter;
class CheckpointReader;

class SteadyStateMonitor {
 public:
  static constexpr int kSamplesPerWindow = 20;  // enough to average out particle-passage flicker in a window
  static constexpr int kQuietWindows = 3;

  SteadyStateMonitor(const SteadySpec& spec, std::size_t grid_points);

  double sample_interval_s() const { return spec_.window_s / kSamplesPerWindow; }
  // One sample of the grid fields; dry points count as depth 0 and discharge 0.
  void add_sample(double time_s, const ProfileFields& grid);
  bool steady() const { return steady_; }
  double steady_time_s() const { return steady_time_s_; }  // end of the last of the quiet windows
  // Means over the last completed window at each grid point (depth and discharge 0 where dry; velocity NaN where
  // dry throughout), and that window's start and end.
  struct WindowMeans {
    std::vector<double> water_depth_m, velocity_m_per_s, discharge_m3_per_s;
    double start_s = 0.0, end_s = 0.0;
  };
  const WindowMeans& last_window() const { return last_window_; }
  // Residuals of the last completed window (infinite before two windows are complete).
  double depth_residual() const { return depth_residual_; }
  double discharge_residual() const { return discharge_residual_; }

  // The window under way and the ones before, under prefix (output/checkpoint_file.hpp), and back.
  void save(CheckpointWriter& checkpoint, const std::string& prefix) const;
  void restore(const CheckpointReader& checkpoint, const std::string& prefix);

 private:
  SteadySpec spec_;
  std::vector<double> depth_sum_, discharge_sum_, velocity_sum_;
  std::vector<int> wet_samples_;
  WindowMeans last_window_;
  double window_start_s_ = 0.0;
  int samples_ = 0;
  int windows_ = 0;
  int quiet_windows_ = 0;  // consecutive comparisons below the tolerance
  bool steady_ = false;
  double steady_time_s_ = 0.0;
  double depth_residual_, discharge_residual_;
};

}  // namespace swesph
