// The transport module: constituents carried on the SPH particles, one registered particle column each
// ("concentration_<name>", mass per volume). Advection is exact: the particles carry their concentration.
// Each flow step of dt is followed by the transport step over the same dt, split by Strang:
//   sources (spills due, continuous releases)  ->  reactions dt/2  ->  dispersion dt  ->  reactions dt/2
// Reactions: first-order decay k(T) = k20 theta^(T - 20) (pollutants); settling, deposition and erosion against
// a bed store on fixed nodes (suspended sediment), integrated exactly (each term is linear in C over a half
// step) or by Boost.Odeint's error-controlled Dormand-Prince stepper per particle (reactions = "odeint").
// Dispersion: sph_dispersion.hpp, explicit sub-steps that keep concentrations non-negative.
// Every kilogram is booked in a MassLedger per constituent (mass_ledger.hpp).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/module_hook.hpp"
#include "transport/bed_store.hpp"
#include "transport/mass_ledger.hpp"
#include "transport/sph_dispersion.hpp"
#include "transport/transport_settings.hpp"

namespace swesph::transport {

// Makes the [transport] table known to the case reader and the simulation.
void register_transport_module();

// Counters for the run summary and the benchmarks.
struct TransportStats {
  long long transport_steps = 0;
  long long dispersion_substeps = 0;
  long long largest_substeps = 0;
  long long odeint_steps = 0;  // accepted steps of the controlled stepper, summed over particles
};

class TransportModule final : public StepHook {
 public:
  TransportModule(TransportSettings settings, const Scene& scene);

  void attach(ModuleColumns columns, const FlowView& flow) override;
  void leaving(const ParticleSet& particles, const std::vector<bool>& leaving, EndSide side) override;
  void entered(ModuleColumns columns, const ParticleSet& particles, std::size_t first, EndSide side,
               double time_s) override;
  void after_step(ModuleColumns columns, const FlowView& flow, double dt_s) override;

  bool moves_bed() const override { return settings_.exner; }
  double bed_change_m(double x_m) const override;
  std::vector<ModuleField> fields() const override;
  std::vector<double> field_at(std::size_t field, std::span<const double> chainage_m,
                               const FlowView& flow) const override;
  std::vector<ModuleScalar> scalars() const override;
  std::string summary() const override;
  // transport_checkpoint.cpp: the ledgers, the bed stores, which spills are done, the counters.
  void save_state(CheckpointWriter& checkpoint, const std::string& prefix) const override;
  void restore_state(const CheckpointReader& checkpoint, const std::string& prefix) override;

  const TransportSettings& settings() const { return settings_; }
  const MassLedger& ledger(std::size_t constituent) const { return ledgers_[constituent]; }
  const TransportStats& stats() const { return stats_; }
  static std::string column_name(const ConstituentSpec& constituent) { return "concentration_" + constituent.name; }
  // The bed store of a suspended-sediment constituent (nullptr for a pollutant).
  const BedStore* bed(std::size_t constituent) const;
  double settling_velocity_m_per_s(std::size_t constituent) const { return settling_velocity_[constituent]; }

 private:
  double mass_in_water(const ParticleSet& particles, std::size_t constituent) const;
  // Adds mass_kg at chainage_m over the particles within the kernel's reach, weights summing to 1.
  void add_mass_at(ModuleColumns& columns, const ParticleSet& particles, std::size_t constituent, double chainage_m,
                   double mass_kg);
  void apply_sources(ModuleColumns& columns, const FlowView& flow, double dt_s);
  void react(ModuleColumns& columns, const FlowView& flow, double dt_s);
  void disperse(ModuleColumns& columns, const FlowView& flow, double dt_s);
  // Each cloud entry's value of a column: real particles their own, ghosts their source's, buffer particles the
  // inflow concentration (water entering) or the end particle's (water leaving).
  std::vector<double> on_cloud(const Eigen::ArrayXd& column, const ConstituentSpec& constituent,
                               const NeighbourCloud& cloud, double time_s) const;
  double dispersion_coefficient_m2_per_s(double depth_m, double velocity_m_per_s, double position_m,
                                         const CrossSection& section) const;
  double bed_manning_n() const;

  TransportSettings settings_;
  double gravity_m_per_s2_ = 9.81, length_m_ = 0.0, dry_depth_m_ = 1e-3;
  bool per_unit_width_ = false;
  BoundaryType left_end_ = BoundaryType::Wall, right_end_ = BoundaryType::Wall;
  std::optional<double> scene_manning_n_;
  Kernel kernel_;
  std::vector<MassLedger> ledgers_;
  std::vector<std::optional<BedStore>> beds_;  // per constituent; sediment only
  std::vector<double> settling_velocity_;      // m/s, per constituent (0 for pollutants)
  std::vector<bool> spilled_;
  double time_s_ = 0.0;
  SphDispersion dispersion_;
  TransportStats stats_;
};

}  // namespace swesph::transport
