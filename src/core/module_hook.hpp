// Optional modules (modules/transport) attach to the solver here, and only here. A module owns one top-level table
// of the case file and, when a case has that table, a StepHook that the simulation calls at fixed points:
//   attach      once, after the initial particles are placed and their depths known: register the module's
//               particle columns (ParticleSet then carries them through add / erase / reorder) and fill them;
//   leaving     particles about to leave through an end (free outfall or open end), before they are removed;
//   entered     particles that have just come in through an open end (they are the last ones in the set);
//   after_step  after each flow step, the particles at their new positions with their depths known: advance the
//               module's own columns over the step;
//   bed         a module may move the bed (moves_bed, bed_change_m): the flow reads bathymetry + change.
// A module reads the flow (FlowView) and writes only its own columns. It tells the outputs what it adds (fields
// at chainage points, scalars per record, summary lines). The core never includes a module's headers: the program
// registers the modules it was built with (register_module) before reading a case, and a case whose table no
// registered module owns is refused like any unknown table. No table, no hook, nothing evaluated.
#pragma once
#include <toml++/toml.h>

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/particle_set.hpp"
#include "physics/bathymetry.hpp"
#include "physics/cross_section.hpp"
#include "physics/ghost_walls.hpp"
#include "physics/open_boundary.hpp"
#include "scene/scene.hpp"

namespace swesph {

class CheckpointWriter;
class CheckpointReader;

// The flow as a module sees it after a step (or at attach): read-only.
struct FlowView {
  const ParticleSet& particles;  // sorted by position
  const NeighbourCloud& cloud;   // the particles with their ghosts, as the flow's sums saw them
  const CrossSection& section;
  const Bathymetry& bathymetry;
  const Scene& scene;
  double time_s = 0.0;
};

// What a module may do to the particles: register and write its own columns, nothing else.
class ModuleColumns {
 public:
  explicit ModuleColumns(ParticleSet& particles) : particles_(particles) {}
  Eigen::ArrayXd& register_column(const std::string& name) { return particles_.register_column(name); }
  Eigen::ArrayXd& column(const std::string& name) { return particles_.column(name); }

 private:
  ParticleSet& particles_;
};

// A field a module adds to the profile and station files: float (time, chainage) or (time, station).
struct ModuleField {
  std::string name, long_name, units, standard_name;  // standard_name may be empty
};
// A number a module adds to every profile record: double (time), e.g. a mass ledger entry.
struct ModuleScalar {
  std::string name, long_name, units;
  double value = 0.0;
};

class StepHook {
 public:
  virtual ~StepHook() = default;
  virtual void attach(ModuleColumns columns, const FlowView& flow) = 0;
  // leaving[i]: particle i of flow.particles leaves through `side` now (it is removed after this call).
  virtual void leaving(const ParticleSet& particles, const std::vector<bool>& leaving, EndSide side) {
    static_cast<void>(particles), static_cast<void>(leaving), static_cast<void>(side);
  }
  // Particles [first, particles.size()) have just entered through `side` at time_s (their module columns are 0).
  virtual void entered(ModuleColumns columns, const ParticleSet& particles, std::size_t first, EndSide side,
                       double time_s) {
    static_cast<void>(columns), static_cast<void>(particles), static_cast<void>(first), static_cast<void>(side),
        static_cast<void>(time_s);
  }
  // The flow has advanced from flow.time_s - dt_s to flow.time_s.
  virtual void after_step(ModuleColumns columns, const FlowView& flow, double dt_s) = 0;

  // A module that moves the bed (a sediment bed's Exner update): the bed elevation change at x since t = 0 (m),
  // added to the scene's bathymetry wherever the flow reads the bed. Called from several threads: read-only.
  virtual bool moves_bed() const { return false; }
  virtual double bed_change_m(double x_m) const {
    static_cast<void>(x_m);
    return 0.0;
  }

  // Outputs: the fields (values at chainage points, NaN where dry or undefined), the record scalars, and the lines
  // the run summary prints.
  virtual std::vector<ModuleField> fields() const { return {}; }
  virtual std::vector<double> field_at(std::size_t field, std::span<const double> chainage_m,
                                       const FlowView& flow) const {
    static_cast<void>(field), static_cast<void>(flow);
    return std::vector<double>(chainage_m.size(), 0.0);
  }
  virtual std::vector<ModuleScalar> scalars() const { return {}; }
  virtual std::string summary() const { return {}; }

  // Checkpoints (output/checkpoint_file.hpp): everything the module holds beyond its particle columns (which the
  // core saves), under names starting with prefix, so that a restarted run goes on bit for bit. No default: a
  // module with state that forgot it would restart wrong without a word.
  virtual void save_state(CheckpointWriter& checkpoint, const std::string& prefix) const = 0;
  virtual void restore_state(const CheckpointReader& checkpoint, const std::string& prefix) = 0;
};

// Where a module's table came from, for its error messages ("case.toml:12:3: ...").
struct ModuleCaseContext {
  std::string source_name;               // the case file as named (or "<default>")
  std::filesystem::path case_directory;  // relative CSV paths are read from here
  // The --set overrides that named this module's keys: key path ("transport.dispersion_coefficient") and text.
  std::vector<std::pair<std::string, std::string>> set_overrides;
  // "file:line:col" of a node of the module's table as the file gave it.
  std::function<std::string(const toml::node&)> where;
  // Where the value of key_path came from: the --set that gave it, else its place in the file.
  std::string where_value(std::string_view key_path, const toml::node& node) const {
    for (const auto& [path, text] : set_overrides)
      if (path == key_path) return source_name + ": --set " + text;
    return where(node);
  }
};

struct ModuleDescriptor {
  std::string table;        // the case table it owns, e.g. "transport"
  std::string description;  // one line, for the list of allowed tables
  // Validates the table (with --set overrides already applied) into settings; throws CaseError naming the file,
  // line and key, the value and what is allowed.
  std::function<std::shared_ptr<const ModuleSettings>(const toml::table&, const ModuleCaseContext&)> read;
  // Checks the settings against the rest of the scene (optional; throws CaseError).
  std::function<void(const ModuleSettings&, const Scene&, const ModuleCaseContext&)> check;
  // The scene's hook from its settings.
  std::function<std::unique_ptr<StepHook>(const ModuleSettings&, const Scene&)> build;
};

// Registers a module (once per table name; registering again replaces it). Not thread-safe: call at start-up.
void register_module(ModuleDescriptor module);
const ModuleDescriptor* find_module(std::string_view table);
std::vector<std::string_view> registered_module_tables();

}  // namespace swesph
