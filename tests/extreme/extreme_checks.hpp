// What every stability-at-the-extremes test checks, in one place: a step monitor for Simulation::advance_to's
// on_step callback that, after every step, looks for a non-finite position, velocity or depth and a depth that is
// not positive (independently of the Simulation's own check_state), and tracks the total energy
//   E = sum_i V_i (u_i^2 / 2 + g (z_i + d_i / 2))      (per unit width in a unit-width channel)
// i.e. kinetic energy plus the potential energy of each particle's water column above the datum. In a closed,
// frictionless channel E can only fall (Monaghan viscosity dissipates, nothing else does work), so the monitor
// records the largest rise of E from one step to the next and from one record to the next, relative to E at the
// start. Round-off in E: the depths are solved to numerics.depth_tolerance = 1e-12 relative, so E carries a noise
// of about 1e-12 of its potential part each step.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/simulation.hpp"

namespace swesph::extreme {

// Relative rise of E counted as round-off: ten times the depth solve's relative tolerance (1e-12).
constexpr double kEnergyRoundOff = 1e-11;
// The ledger of a closed (walled) channel, and of one with open ends: initial + in - out = now.
constexpr double kLedgerTolerance = 1e-12;

inline double total_energy(const Simulation& sim) {
  const ParticleSet& p = sim.particles();
  const double g = sim.scene().gravity_m_per_s2;
  long double sum = 0.0L;  // a long sum of positive terms: accumulate in extended precision
  for (Eigen::Index i = 0; i < p.position_m.size(); ++i) {
    const double u = p.velocity_m_per_s[i];
    sum += static_cast<long double>(p.volume[i] * (0.5 * u * u + g * (p.bed_elevation_m[i] + 0.5 * p.depth_m[i])));
  }
  return static_cast<double>(sum);
}

class StepMonitor {
 public:
  explicit StepMonitor(const Simulation& sim) : initial_energy_(total_energy(sim)), previous_(initial_energy_) {
    record_previous_ = initial_energy_;
    inspect(sim);
  }

  // The on_step callback.
  void operator()(const Simulation& sim) {
    ++steps_;
    inspect(sim);
    const double e = total_energy(sim);
    const double rise = (e - previous_) / std::abs(initial_energy_);
    if (rise > max_step_rise_) {
      max_step_rise_ = rise;
      max_step_rise_time_s_ = sim.time_s();
    }
    previous_ = e;
  }
  // Call at each record time (after advance_to): the rise since the previous record.
  void record(const Simulation& sim) {
    const double e = total_energy(sim);
    max_record_rise_ = std::max(max_record_rise_, (e - record_previous_) / std::abs(initial_energy_));
    record_previous_ = e;
  }

  bool healthy() const { return problem_.empty(); }
  const std::string& problem() const { return problem_; }
  long long steps() const { return steps_; }
  double min_depth_m() const { return min_depth_m_; }
  double max_speed_m_per_s() const { return max_speed_m_per_s_; }
  double initial_energy() const { return initial_energy_; }
  double energy_change(const Simulation& sim) const {
    return (total_energy(sim) - initial_energy_) / std::abs(initial_energy_);
  }
  double max_step_rise() const { return max_step_rise_; }  // relative to E(0); <= 0 if E never rose
  double max_step_rise_time_s() const { return max_step_rise_time_s_; }
  double max_record_rise() const { return max_record_rise_; }

 private:
  void inspect(const Simulation& sim) {
    const ParticleSet& p = sim.particles();
    for (Eigen::Index i = 0; i < p.position_m.size(); ++i) {
      const double x = p.position_m[i], u = p.velocity_m_per_s[i], d = p.depth_m[i];
      if (problem_.empty() && !(std::isfinite(x) && std::isfinite(u) && std::isfinite(d) && d > 0.0))
        problem_ = "t = " + std::to_string(sim.time_s()) + " s, particle " + std::to_string(i) +
                   ": x = " + std::to_string(x) + " m, u = " + std::to_string(u) + " m/s, d = " + std::to_string(d) +
                   " m";
      min_depth_m_ = std::min(min_depth_m_, d);
      max_speed_m_per_s_ = std::max(max_speed_m_per_s_, std::abs(u));
    }
  }

  double initial_energy_, previous_, record_previous_;
  long long steps_ = 0;
  std::string problem_;
  double min_depth_m_ = std::numeric_limits<double>::infinity(), max_speed_m_per_s_ = 0.0;
  double max_step_rise_ = -std::numeric_limits<double>::infinity(), max_step_rise_time_s_ = 0.0;
  double max_record_rise_ = -std::numeric_limits<double>::infinity();
};

inline std::span<const double> span_of(const Eigen::ArrayXd& a) {
  return {a.data(), static_cast<std::size_t>(a.size())};
}

// interval, 2 interval, ..., end_s (the last one exactly end_s).
inline std::vector<double> record_times(double interval_s, double end_s) {
  std::vector<double> times;
  for (int k = 1; static_cast<double>(k) * interval_s < end_s * (1.0 - 1e-12); ++k)
    times.push_back(static_cast<double>(k) * interval_s);
  times.push_back(end_s);
  return times;
}

// Advances through the record times, the monitor watching every step and taking each record; at_record (if given)
// runs at each record time. Returns the InstabilityError's diagnosis if the run stopped with one.
inline std::optional<std::string> advance_through(Simulation& sim, StepMonitor& monitor,
                                                  const std::vector<double>& times,
                                                  const std::function<void(const Simulation&)>& at_record = {}) {
  try {
    for (const double t : times) {
      sim.advance_to(t, [&monitor](const Simulation& s) { monitor(s); });
      monitor.record(sim);
      if (at_record) at_record(sim);
    }
  } catch (const InstabilityError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

// The claims every closed, frictionless run makes: finite and positive all along, the ledger closed with nothing
// booked out and no particle lost, and E not rising from one record to the next beyond round-off. The largest
// per-step rise is printed beside it (the leap-frog's energy error, O(dt^2) and oscillating, is not round-off).
inline void expect_sound_closed_run(const Simulation& sim, const StepMonitor& monitor, std::size_t initial_count) {
  EXPECT_TRUE(monitor.healthy()) << monitor.problem();
  EXPECT_GT(monitor.min_depth_m(), 0.0);
  EXPECT_LT(std::abs(sim.ledger().relative_imbalance()), kLedgerTolerance);
  EXPECT_EQ(sim.ledger().outflow(), 0.0);
  EXPECT_EQ(sim.particles().size(), initial_count);
  EXPECT_LE(monitor.max_record_rise(), kEnergyRoundOff) << "E rose between records";
  std::cout << "  " << monitor.steps() << " steps; min depth " << monitor.min_depth_m() << " m, max |u| "
            << monitor.max_speed_m_per_s() << " m/s; ledger " << sim.ledger().relative_imbalance()
            << "; E(end)/E(0) - 1 " << monitor.energy_change(sim) << ", largest rise between records "
            << monitor.max_record_rise() << ", in one step " << monitor.max_step_rise()
            << " (at t = " << monitor.max_step_rise_time_s() << " s)\n";
}

}  // namespace swesph::extreme
