// SPH interpolation of particle fields onto fixed chainage points, for the profile output.
//
// Depth is the solver's summation evaluated at the point, measured from the bed there (the surface-datum form
// of wetted_area_summation.hpp), each particle with its own smoothing length (there is no point smoothing
// length to gather with), with the particle's footprint V_j/d_j (m, or m^2 for a channel of width B):
//     depth(x)    = sum_j (V_j/d_j) (d_j + z_j - z(x)) W(x - x_j, l_j) / B(x)
// so that it tapers to zero across a wet/dry front as the exact solutions do (a Shepard-normalised depth would
// carry the last particle's depth a whole support beyond it: 3.7-4.4 times the RMS error on the dry-bed dam
// break). The sum is truncated where the particles end, so pass the particles WITH their ghosts (mirrored at
// walls, extended at open ends): the output then sees the water beyond each end. Velocity is Shepard-normalised:
//     velocity(x) = sum_j (V_j/d_j) u_j W(x - x_j, l_j) / sum_j (V_j/d_j) W(x - x_j, l_j)
// W is the run's kernel (support 2l). A point with no particle within support, or with depth below the
// dry threshold, is dry: depth 0, wet 0, and surface, velocity and discharge NaN (written as _FillValue).
// Discharge is the particles' volume flux Q_j = V_j u_j / s_j, s_j half the distance between particle j's
// neighbours (the rate at which particles of volume V_j pass a point), Shepard-normalised like the velocity:
//     discharge(x) = sum_j (V_j/d_j) Q_j W / sum_j (V_j/d_j) W
// In a steady flow every particle carries the same flux, so the profile reads it uniform even where the summed
// depth is least accurate (a bed step or kink under the particles): depth * velocity there was off by up to 9 %
// on the paper's transcritical hump. Bed elevation is always filled; surface = depth + bed.
#pragma once
#include <functional>
#include <span>
#include <vector>

#include "scene/scene.hpp"

namespace swesph {

// Read-only view of the particle columns the interpolation needs; all spans have the same length and the
// particles are sorted by position (the neighbour search is a binary search).
struct ParticleView {
  std::span<const double> position_m;
  std::span<const double> volume;  // m^3 (channel of width B), or m^2 per unit width
  std::span<const double> depth_m;
  std::span<const double> smoothing_length_m;
  std::span<const double> velocity_m_per_s;  // positive downstream (increasing chainage)
  // Bed elevation at each particle (m). When given, the water SURFACE d_j + z_j is interpolated and the
  // depth at a point is that surface minus the bed there: the surface is smooth where the bed steps.
  std::span<const double> bed_elevation_m = {};
};

// Fields at the chainage points, one entry per point, in the order of the chainage given.
struct ProfileFields {
  std::vector<double> water_depth_m;              // 0 at dry points
  std::vector<double> water_surface_elevation_m;  // NaN at dry points
  std::vector<double> bed_elevation_m;            // always filled
  std::vector<double> velocity_m_per_s;           // NaN at dry points
  std::vector<double> discharge_m3_per_s;         // NaN at dry points; m^2/s for unit width (width_at == 1)
  std::vector<signed char> wet;                   // 1 wet, 0 dry
  std::vector<double> froude_number;              // |u| / sqrt(g d); NaN at dry points; filled by add_froude_numbers
};

// Fr = |u| / sqrt(g d) at each point (the depth is the hydraulic depth A/B of the sections supported so far).
void add_froude_numbers(ProfileFields& fields, double gravity_m_per_s2);

// Interpolates the particle fields onto chainage_m (m, any order). dry_depth_m is the depth (m) below which a
// point counts as dry; bed_elevation_at and width_at give the bed elevation (m) and the channel width (m; 1 for
// unit width) at a chainage. Cost O(points log particles + points * neighbours).
// Throws std::invalid_argument if the particle columns differ in length, the particles are not sorted by
// position, or a smoothing length is not positive.
ProfileFields interpolate_profile(std::span<const double> chainage_m, const ParticleView& particles, double dry_depth_m,
                                  const std::function<double(double)>& bed_elevation_at,
                                  const std::function<double(double)>& width_at,
                                  KernelType kernel = KernelType::CubicSpline);

}  // namespace swesph
