// The module hook (core/module_hook.hpp), with a module defined here: its table reaches it, its column follows the
// particles through sorting, removal and entry, and it hears of every particle that leaves or enters.
#include "core/module_hook.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/simulation.hpp"
#include "output/checkpoint_file.hpp"
#include "scene/case_file.hpp"

namespace swesph {
namespace {

struct TagSettings final : ModuleSettings {
  double entrant_tag = 0.0;
};

// Tags each particle with its position at t = 0 (entrants with the table's entrant_tag) and counts crossings.
class TagModule final : public StepHook {
 public:
  explicit TagModule(double entrant_tag) : entrant_tag_(entrant_tag) {}
  void attach(ModuleColumns columns, const FlowView& flow) override {
    columns.register_column("tag") = flow.particles.position_m;
  }
  void leaving(const ParticleSet&, const std::vector<bool>& leaving, EndSide side) override {
    for (const bool out : leaving) (side == EndSide::Left ? left_out : right_out) += out ? 1 : 0;
  }
  void entered(ModuleColumns columns, const ParticleSet& particles, std::size_t first, EndSide, double) override {
    Eigen::ArrayXd& tag = columns.column("tag");
    for (std::size_t i = first; i < particles.size(); ++i) tag[static_cast<Eigen::Index>(i)] = entrant_tag_;
    entered_count += static_cast<long long>(particles.size() - first);
  }
  void after_step(ModuleColumns, const FlowView&, double) override { ++steps; }
  void save_state(CheckpointWriter& checkpoint, const std::string& prefix) const override {
    checkpoint.put_integer(prefix + "steps", steps);
  }
  void restore_state(const CheckpointReader& checkpoint, const std::string& prefix) override {
    steps = checkpoint.integer(prefix + "steps");
  }
  long long left_out = 0, right_out = 0, entered_count = 0, steps = 0;

 private:
  double entrant_tag_;
};

void register_tag_module() {
  ModuleDescriptor module;
  module.table = "tag_test";
  module.description = "a test module";
  module.read = [](const toml::table& table, const ModuleCaseContext&) -> std::shared_ptr<const ModuleSettings> {
    auto settings = std::make_shared<TagSettings>();
    settings->entrant_tag = table["entrant_tag"].value_or(0.0);
    return settings;
  };
  module.build = [](const ModuleSettings& settings, const Scene&) -> std::unique_ptr<StepHook> {
    return std::make_unique<TagModule>(dynamic_cast<const TagSettings&>(settings).entrant_tag);
  };
  register_module(std::move(module));
}

constexpr const char* kUniformFlow = R"([scene]
name = "tagged"
duration = 20.0
[channel]
length = 10.0
section = "unit_width"
left_boundary = "open"
right_boundary = "open"
[left_end]
discharge = 1.0
[right_end]
depth = 1.0
[initial]
type = "uniform_depth_flow"
depth = 1.0
discharge = 1.0
[particles]
count = 100
spacing = "uniform"
[output]
times = [20.0]
)";

TEST(ModuleHook, ColumnsFollowTheParticlesThroughOpenEnds) {
  register_tag_module();
  Simulation sim(parse_case(std::string(kUniformFlow) + "[tag_test]\nentrant_tag = -1.0\n", "tag.toml"));
  ASSERT_EQ(sim.modules().size(), 1u);
  sim.advance_to(5.0);
  // At 1 m/s for 5 s: the particles that started at x0 are at x0 + 5; those that entered carry the entrant tag.
  const ParticleSet& p = sim.particles();
  Eigen::ArrayXd& tag = sim.particles().column("tag");
  int originals = 0, entrants = 0;
  for (Eigen::Index i = 0; i < tag.size(); ++i) {
    if (tag[i] == -1.0) {
      ++entrants;
      EXPECT_LT(p.position_m[i], 5.0 + 1e-9);
    } else {
      ++originals;
      EXPECT_NEAR(p.position_m[i], tag[i] + 5.0, 1e-9);
    }
  }
  const auto& module = dynamic_cast<const TagModule&>(*sim.modules().front());
  EXPECT_EQ(originals, 50);
  EXPECT_EQ(entrants, 50);
  EXPECT_EQ(module.entered_count, sim.ledger().left.particles_in);
  EXPECT_EQ(module.right_out, sim.ledger().right.particles_out);
  EXPECT_EQ(module.left_out, 0);
  EXPECT_EQ(module.steps, sim.stats().steps);
}

TEST(ModuleHook, AnUnregisteredTableIsAnUnknownTable) {
  try {
    parse_case(std::string(kUniformFlow) + "[not_a_module]\nx = 1\n", "tag.toml");
    FAIL() << "no error";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown table [not_a_module]"), std::string::npos) << e.what();
  }
}

TEST(ModuleHook, NoTableNoHook) {
  register_tag_module();
  const Simulation sim(parse_case(kUniformFlow, "tag.toml"));
  EXPECT_TRUE(sim.modules().empty());
  EXPECT_FALSE(const_cast<ParticleSet&>(sim.particles()).has_column("tag"));
}

}  // namespace
}  // namespace swesph
