// Longitudinal dispersion by the conservative SPH operator (DESIGN.md section 5; Cleary & Monaghan 1999, in 1D):
//   dC_i/dt = sum_j a_ij (C_j - C_i),   a_ij = (V_j / A_j) (A_i K_i + A_j K_j) F_ij / A_i,
//   F_ij = -x_ij Wbar'_ij / (x_ij^2 + 0.01 lbar^2) >= 0,
// with Wbar' the mean of the kernel gradients at l_i and l_j and lbar their mean, so that V_i a_ij = V_j a_ji: the
// exchanges cancel in pairs and sum_i V_i C_i is conserved exactly. This is (1/A) d/dx (A K dC/dx) of the
// section-averaged advection-dispersion equation (on a lattice, sum_j (V_j/A_j) F_ij x_ij^2 = 1, and the factor
// A_i K_i + A_j K_j = 2 A K supplies the 2 of the Laplacian).
// Time: explicit sub-steps no longer than 1 / max_i sum_j a_ij. Each new C_i is then a convex combination of the
// old values, so no concentration goes negative or past an old extreme, whatever the flow step.
#pragma once
#include <span>
#include <vector>

#include "physics/ghost_walls.hpp"
#include "physics/kernel.hpp"

namespace swesph::transport {

class SphDispersion {
 public:
  // The pair rates a_ij (1/s) of the cloud's real particles with every cloud entry within support, from each
  // entry's dispersion coefficient (m2/s; one per cloud entry, ghosts included).
  void build(const NeighbourCloud& cloud, std::span<const double> coefficient_m2_per_s, const Kernel& kernel);

  // The sub-steps dt needs (at least 1).
  std::size_t substeps(double dt_s) const;

  // Mass (concentration x volume) that moved into the channel from the entries beyond each end.
  struct BoundaryExchange {
    double left = 0.0, right = 0.0;
  };
  // Advances the real entries of `concentration` (one per cloud entry; the ghost entries hold the values beyond the
  // ends and stay fixed) by dt in `substeps` equal steps.
  BoundaryExchange advance(std::span<double> concentration, double dt_s, std::size_t substeps,
                           const NeighbourCloud& cloud) const;

  double largest_rate_sum_per_s() const { return largest_rate_sum_; }

 private:
  std::vector<std::size_t> offsets_;  // pairs of real particle k: [offsets_[k], offsets_[k+1])
  std::vector<std::size_t> neighbour_;
  std::vector<double> rate_;
  // build's F_ij of every pair, entry by entry in cloud order: computed once (two kernel gradients each) in the
  // normalisation pass, read again by the rate pass. A member so that its memory is reused from build to build.
  std::vector<double> pair_factor_;
  mutable std::vector<double> change_;
  double largest_rate_sum_ = 0.0;
};

}  // namespace swesph::transport
