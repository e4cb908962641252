// The transport module's part of a checkpoint. The concentrations are particle columns, which the core saves; the
// rest of the module's state is here: per constituent its mass ledger and bed store, which spills have been made,
// the module's clock and its counters. Nothing else carries from step to step (odeint starts every particle's
// integration afresh each half step), so a restarted run goes on bit for bit.
#include <fmt/format.h>

#include "output/checkpoint_file.hpp"
#include "transport/transport_module.hpp"

namespace swesph::transport {

namespace {

template <class Ledger, class F>
void for_each_ledger_entry(Ledger& ledger, F&& f) {
  f("initial", ledger.initial);
  f("inflow", ledger.inflow);
  f("outflow", ledger.outflow);
  f("sources", ledger.sources);
  f("decay", ledger.decay);
  f("deposition", ledger.deposition);
  f("erosion", ledger.erosion);
  f("now", ledger.now);
}

template <class Stats, class F>
void for_each_counter(Stats& stats, F&& f) {
  f("stats.transport_steps", stats.transport_steps);
  f("stats.dispersion_substeps", stats.dispersion_substeps);
  f("stats.largest_substeps", stats.largest_substeps);
  f("stats.odeint_steps", stats.odeint_steps);
}

}  // namespace

void TransportModule::save_state(CheckpointWriter& checkpoint, const std::string& prefix) const {
  checkpoint.put(prefix + "time_s", time_s_);
  for (std::size_t c = 0; c < settings_.constituents.size(); ++c) {
    const std::string at = prefix + settings_.constituents[c].name + ".";
    for_each_ledger_entry(ledgers_[c],
                          [&](const char* name, double value) { checkpoint.put(at + "ledger." + name, value); });
    if (beds_[c]) checkpoint.put(at + "bed_mass_kg", beds_[c]->mass_kg());
  }
  std::vector<double> spilled(spilled_.begin(), spilled_.end());
  checkpoint.put(prefix + "spilled", spilled);
  for_each_counter(stats_, [&](const char* name, long long value) { checkpoint.put_integer(prefix + name, value); });
}

void TransportModule::restore_state(const CheckpointReader& checkpoint, const std::string& prefix) {
  time_s_ = checkpoint.number(prefix + "time_s");
  for (std::size_t c = 0; c < settings_.constituents.size(); ++c) {
    const std::string at = prefix + settings_.constituents[c].name + ".";
    for_each_ledger_entry(ledgers_[c],
                          [&](const char* name, double& value) { value = checkpoint.number(at + "ledger." + name); });
    if (!beds_[c]) continue;
    const std::vector<double>& mass = checkpoint.array(at + "bed_mass_kg");
    if (mass.size() != beds_[c]->size())
      throw CheckpointError(fmt::format("checkpoint '{}': {}bed_mass_kg has {} nodes, the case's bed {}",
                                        checkpoint.path().string(), at, mass.size(), beds_[c]->size()));
    beds_[c]->mass_kg() = mass;
  }
  const std::vector<double>& spilled = checkpoint.array(prefix + "spilled");
  if (spilled.size() != spilled_.size())
    throw CheckpointError(fmt::format("checkpoint '{}': {} spills, the case has {}", checkpoint.path().string(),
                                      spilled.size(), spilled_.size()));
  for (std::size_t k = 0; k < spilled.size(); ++k) spilled_[k] = spilled[k] != 0.0;
  for_each_counter(stats_, [&](const char* name, long long& value) { value = checkpoint.integer(prefix + name); });
}

}  // namespace swesph::transport
