// The checkpoint file (output/checkpoint_file.hpp): every kind of entry comes back with the same bits, a file that
// is not a checkpoint or lacks an entry is refused with a message naming the file and the entry, and a checkpoint
// is replaced whole, never left half-written.
#include "output/checkpoint_file.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>

#include "output/profile_writer.hpp"
#include "support/scratch_directory_test.hpp"

namespace swesph {
namespace {

class CheckpointFile : public testing::ScratchDirectoryTest {};

TEST_F(CheckpointFile, EveryEntryComesBackWithTheSameBits) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), tiny = std::numeric_limits<double>::denorm_min();
  const std::vector<double> values{0.1, -0.0, nan, -std::numeric_limits<double>::infinity(), tiny, 1.0 / 3.0};
  CheckpointWriter writer;
  writer.put("particles.position_m", values);
  writer.put("particles.empty", std::vector<double>{});
  writer.put("time_s", 0.1 + 0.2);
  writer.put_integer("stats.steps", std::numeric_limits<long long>::max());
  writer.put_text("case.sha256", "abc");
  const std::filesystem::path path = output_dir_ / "run_checkpoint.nc";
  writer.write(path);
  EXPECT_FALSE(std::filesystem::exists(output_dir_ / "run_checkpoint.nc.partial"));

  const CheckpointReader reader(path);
  const std::vector<double>& back = reader.array("particles.position_m");
  ASSERT_EQ(back.size(), values.size());
  for (std::size_t k = 0; k < values.size(); ++k)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back[k]), std::bit_cast<std::uint64_t>(values[k])) << k;
  EXPECT_TRUE(reader.array("particles.empty").empty());
  EXPECT_EQ(std::bit_cast<std::uint64_t>(reader.number("time_s")), std::bit_cast<std::uint64_t>(0.1 + 0.2));
  EXPECT_EQ(reader.integer("stats.steps"), std::numeric_limits<long long>::max());
  EXPECT_EQ(reader.text("case.sha256"), "abc");
  EXPECT_EQ(reader.arrays_under("particles."), (std::vector<std::string>{"empty", "position_m"}));
  EXPECT_TRUE(reader.has("time_s"));
  EXPECT_FALSE(reader.has("time"));
}

TEST_F(CheckpointFile, ANewCheckpointReplacesTheOldWhole) {
  const std::filesystem::path path = output_dir_ / "run_checkpoint.nc";
  CheckpointWriter first, second;
  first.put("time_s", 1.0);
  first.put("only_in_the_first", 1.0);
  second.put("time_s", 2.0);
  first.write(path);
  second.write(path);
  const CheckpointReader reader(path);
  EXPECT_EQ(reader.number("time_s"), 2.0);
  EXPECT_FALSE(reader.has("only_in_the_first"));

  // A write that fails (netCDF refuses a name with '/') leaves the last checkpoint whole and no partial file.
  CheckpointWriter failing;
  failing.put("time_s", 3.0);
  failing.put("not/a/name", 1.0);
  EXPECT_THROW(failing.write(path), OutputError);
  EXPECT_FALSE(std::filesystem::exists(output_dir_ / "run_checkpoint.nc.partial"));
  EXPECT_EQ(CheckpointReader(path).number("time_s"), 2.0);
}

TEST_F(CheckpointFile, RefusesAFileThatIsNoCheckpointAndNamesAMissingEntry) {
  const std::filesystem::path profile = output_dir_ / "run.nc";
  {
    ProfileWriter writer(profile, ProfileLayout::straight(std::vector<double>{0.0, 1.0}), {}, {}, false);
    writer.close();
  }
  try {
    CheckpointReader reader(profile);
    ADD_FAILURE() << "a profile file was read as a checkpoint";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("run.nc': not a swesph checkpoint"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CheckpointReader(output_dir_ / "absent.nc"), CheckpointError);

  CheckpointWriter writer;
  writer.put("time_s", 1.0);
  writer.write(output_dir_ / "run_checkpoint.nc");
  const CheckpointReader reader(output_dir_ / "run_checkpoint.nc");
  try {
    reader.array("particles.position_m");
    ADD_FAILURE() << "a missing entry was read";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("has no array 'particles.position_m'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(reader.integer("time_s"), CheckpointError);  // a number, not an integer
}

}  // namespace
}  // namespace swesph
