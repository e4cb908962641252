// Unit tests of the particle file (CF indexed ragged trajectories): trajectories open as particles arrive, the file
// reads back through netCDF-C and xarray as written, synced records survive a killed writer, an existing file is
// never clobbered without --overwrite, and invalid snapshots are refused before anything is written.
#include "output/particle_writer.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>
#include <signal.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/netcdf_read_back.hpp"
#include "support/process.hpp"
#include "support/scratch_directory_test.hpp"

// The suite is named for the class it tests, so the fixture takes that name here, outside namespace swesph, and
// the class itself is spelled swesph::ParticleTrajectoryWriter.
namespace {

using swesph::OutputError;
using swesph::ParticleSnapshot;
using swesph::testing::quoted;
using swesph::testing::ReadOnlyNetcdfFile;

class ParticleTrajectoryWriter : public swesph::testing::ScratchDirectoryTest {};

// Ids beyond the int32 range, which a long run with open ends can reach.
constexpr long long id_base = 4'000'000'000;

// Record r holds particles j = r, r + 1, r + 2, listed newest first: between records one particle leaves through
// the downstream end and one enters at the upstream end, so every record opens one trajectory (the first, three).
struct SampleSnapshot {
  std::vector<long long> id;
  std::vector<double> chainage_m, velocity_m_per_s, depth_m, volume, bed_elevation_m;

  ParticleSnapshot view() const {
    return {.particle_id = id,
            .chainage_m = chainage_m,
            .velocity_m_per_s = velocity_m_per_s,
            .depth_m = depth_m,
            .volume = volume,
            .bed_elevation_m = bed_elevation_m};
  }
};

SampleSnapshot sample_snapshot(std::size_t record) {
  SampleSnapshot snapshot;
  const auto r = static_cast<double>(record);
  for (std::size_t j = record + 3; j-- > record;) {
    const auto age = static_cast<double>(record + 2 - j);  // records since the particle entered
    const auto x = 0.75 * age + 0.01 * static_cast<double>(j) + 1.0 / 3.0;
    snapshot.id.push_back(id_base + static_cast<long long>(j));
    snapshot.chainage_m.push_back(x);
    snapshot.velocity_m_per_s.push_back(0.5 + 0.1 * static_cast<double>(j) - 0.01 * r);
    snapshot.depth_m.push_back(1.0 / 3.0 + 0.01 * static_cast<double>(j) + 0.001 * r);
    snapshot.volume.push_back(0.05 * snapshot.depth_m.back());
    snapshot.bed_elevation_m.push_back(0.2 - 0.001 * x);
  }
  return snapshot;
}

// Exactly representable in binary, so that xarray's decoding to nanoseconds is exact too.
double sample_time_s(std::size_t record) { return 0.25 * static_cast<double>(record * (record + 1)); }

swesph::OutputMetadata sample_metadata() {
  swesph::OutputMetadata metadata;
  metadata.scene_name = "open_channel_inflow";
  metadata.case_file = "/cases/open_channel_inflow.toml";
  metadata.case_file_sha256 = std::string(64, 'a');
  metadata.time_units = "seconds since 2024-05-01 06:00:00";
  return metadata;
}

void write_sample_file(const std::filesystem::path& path, std::size_t records,
                       const swesph::WriterSettings& settings = {}) {
  swesph::ParticleTrajectoryWriter writer(path, sample_metadata(), settings, /*overwrite=*/false);
  for (std::size_t r = 0; r < records; ++r) writer.write_record(sample_time_s(r), sample_snapshot(r).view());
  writer.close();
}

// Every observation of the first `records` sample records, as a reader sees it: its particle id found through
// trajectory_index, and its values (floats as stored).
void expect_sample_records(const ReadOnlyNetcdfFile& netcdf, std::size_t records) {
  const std::size_t observations = 3 * records;
  const std::size_t trajectories = records + 2;
  ASSERT_GE(netcdf.dimension_length("obs"), observations);
  ASSERT_GE(netcdf.dimension_length("trajectory"), trajectories);
  const auto ids = netcdf.values<long long>("trajectory", trajectories);
  const auto index = netcdf.values<int>("trajectory_index", observations);
  const auto time = netcdf.values<double>("time", observations);
  const auto chainage = netcdf.values<double>("chainage", observations);
  const auto velocity = netcdf.values<float>("velocity", observations);
  const auto depth = netcdf.values<float>("water_depth", observations);
  const auto volume = netcdf.values<double>("volume", observations);
  const auto bed = netcdf.values<float>("bed_elevation", observations);
  for (std::size_t r = 0; r < records; ++r) {
    const SampleSnapshot expected = sample_snapshot(r);
    for (std::size_t k = 0; k < 3; ++k) {
      SCOPED_TRACE("record " + std::to_string(r) + ", particle " + std::to_string(k));
      const std::size_t o = 3 * r + k;
      ASSERT_GE(index[o], 0);
      ASSERT_LT(static_cast<std::size_t>(index[o]), trajectories);
      EXPECT_EQ(ids[static_cast<std::size_t>(index[o])], expected.id[k]);
      EXPECT_EQ(time[o], sample_time_s(r));
      EXPECT_EQ(chainage[o], expected.chainage_m[k]);
      EXPECT_EQ(velocity[o], static_cast<float>(expected.velocity_m_per_s[k]));
      EXPECT_EQ(depth[o], static_cast<float>(expected.depth_m[k]));
      EXPECT_EQ(volume[o], expected.volume[k]);
      EXPECT_EQ(bed[o], static_cast<float>(expected.bed_elevation_m[k]));
    }
  }
}

TEST_F(ParticleTrajectoryWriter, ParticlesArrivingLaterOpenNewTrajectories) {
  const std::filesystem::path path = output_dir_ / "particles.nc";
  {
    swesph::ParticleTrajectoryWriter writer(path, sample_metadata(), {}, false);
    const std::array<std::size_t, 3> trajectories_after{3, 4, 5};
    for (std::size_t r = 0; r < 3; ++r) {
      writer.write_record(sample_time_s(r), sample_snapshot(r).view());
      EXPECT_EQ(writer.records_written(), r + 1);
      EXPECT_EQ(writer.trajectories(), trajectories_after[r]);
      EXPECT_EQ(writer.observations_written(), 3 * (r + 1));
    }
    writer.close();
  }
  const ReadOnlyNetcdfFile netcdf(path);
  ASSERT_EQ(netcdf.status, NC_NOERR) << nc_strerror(netcdf.status);
  ASSERT_EQ(netcdf.dimension_length("trajectory"), 5u);
  ASSERT_EQ(netcdf.dimension_length("obs"), 9u);
  // Records list particles newest first: {2, 1, 0}, {3, 2, 1}, {4, 3, 2} (ids id_base + j).
  EXPECT_EQ(netcdf.values<long long>("trajectory", 5),
            (std::vector<long long>{id_base + 2, id_base + 1, id_base + 0, id_base + 3, id_base + 4}));
  EXPECT_EQ(netcdf.values<int>("trajectory_index", 9), (std::vector<int>{0, 1, 2, 3, 0, 1, 4, 3, 0}));
}

TEST_F(ParticleTrajectoryWriter, ReadBackWithNetcdfCMatchesWhatWasWritten) {
  const std::filesystem::path path = output_dir_ / "particles.nc";
  swesph::WriterSettings settings;
  settings.deflate_level = 3;
  write_sample_file(path, 4, settings);

  const ReadOnlyNetcdfFile netcdf(path);
  ASSERT_EQ(netcdf.status, NC_NOERR) << nc_strerror(netcdf.status);
  int format = 0;
  ASSERT_EQ(nc_inq_format(netcdf.ncid, &format), NC_NOERR);
  EXPECT_EQ(format, NC_FORMAT_NETCDF4);
  int unlimited_count = 0;
  ASSERT_EQ(nc_inq_unlimdims(netcdf.ncid, &unlimited_count, nullptr), NC_NOERR);
  EXPECT_EQ(unlimited_count, 2) << "obs and trajectory both grow";
  EXPECT_EQ(netcdf.dimension_length("obs"), 12u);
  EXPECT_EQ(netcdf.dimension_length("trajectory"), 6u);
  expect_sample_records(netcdf, 4);

  EXPECT_EQ(netcdf.type("trajectory"), NC_INT64);
  EXPECT_EQ(netcdf.type("trajectory_index"), NC_INT);
  EXPECT_EQ(netcdf.type("time"), NC_DOUBLE);
  EXPECT_EQ(netcdf.type("chainage"), NC_DOUBLE);
  EXPECT_EQ(netcdf.type("volume"), NC_DOUBLE);
  for (const char* name : {"velocity", "water_depth", "bed_elevation"}) EXPECT_EQ(netcdf.type(name), NC_FLOAT);

  EXPECT_EQ(netcdf.text_attribute(nullptr, "Conventions"), "CF-1.8");
  EXPECT_EQ(netcdf.text_attribute(nullptr, "featureType"), "trajectory");
  EXPECT_NE(netcdf.text_attribute(nullptr, "source").find(std::string(64, 'a')), std::string::npos);
  EXPECT_EQ(netcdf.text_attribute("trajectory", "cf_role"), "trajectory_id");
  EXPECT_EQ(netcdf.text_attribute("trajectory_index", "instance_dimension"), "trajectory");
  EXPECT_EQ(netcdf.text_attribute("time", "units"), "seconds since 2024-05-01 06:00:00");
  EXPECT_EQ(netcdf.text_attribute("time", "calendar"), "standard");
  EXPECT_EQ(netcdf.text_attribute("time", "axis"), "T");
  EXPECT_EQ(netcdf.text_attribute("chainage", "long_name"), "distance along channel centreline from upstream boundary");
  EXPECT_EQ(netcdf.text_attribute("chainage", "_FillValue"), "(absent)");
  EXPECT_EQ(netcdf.text_attribute("velocity", "standard_name"), "sea_water_x_velocity");
  EXPECT_EQ(netcdf.text_attribute("velocity", "units"), "m s-1");
  EXPECT_EQ(netcdf.text_attribute("water_depth", "standard_name"), "sea_floor_depth_below_sea_surface");
  EXPECT_EQ(netcdf.text_attribute("volume", "units"), "m3");
  EXPECT_EQ(netcdf.text_attribute("bed_elevation", "standard_name"), "ground_level_altitude");
  EXPECT_EQ(netcdf.text_attribute("bed_elevation", "positive"), "up");
  for (const char* name : {"velocity", "water_depth", "volume", "bed_elevation"}) {
    EXPECT_EQ(netcdf.text_attribute(name, "coordinates"), "time x y chainage") << name;
  }

  for (const char* name :
       {"trajectory", "trajectory_index", "time", "chainage", "velocity", "water_depth", "volume", "bed_elevation"}) {
    int storage = -1;
    std::size_t chunk = 0;
    ASSERT_EQ(nc_inq_var_chunking(netcdf.ncid, netcdf.variable(name), &storage, &chunk), NC_NOERR) << name;
    EXPECT_EQ(storage, NC_CHUNKED) << name;
    EXPECT_EQ(chunk, 4096u) << name;
    int shuffle = 0, deflate = 0, level = 0;
    ASSERT_EQ(nc_inq_var_deflate(netcdf.ncid, netcdf.variable(name), &shuffle, &deflate, &level), NC_NOERR) << name;
    EXPECT_EQ(deflate, 1) << name;
    EXPECT_EQ(level, 3) << name;
  }
}

// A user's view: xarray decodes the file, and one particle's track is its observations selected through
// trajectory_index; the script is given the positions and times this test wrote for that particle.
TEST_F(ParticleTrajectoryWriter, XarrayOpensItAndGroupsObservationsByTrajectory) {
  if (!swesph::testing::python_has_xarray()) GTEST_SKIP() << "/usr/bin/python3 lacks xarray or netCDF4";
  const std::filesystem::path path = output_dir_ / "particles.nc";
  constexpr std::size_t records = 5;
  write_sample_file(path, records);

  // Particle j = 3 is in records 1, 2 and 3.
  const long long followed_id = id_base + 3;
  std::ostringstream chainage_m, time_s;
  chainage_m << std::setprecision(17);
  for (std::size_t r = 1; r <= 3; ++r) {
    const SampleSnapshot snapshot = sample_snapshot(r);
    for (std::size_t k = 0; k < 3; ++k) {
      if (snapshot.id[k] == followed_id) chainage_m << snapshot.chainage_m[k] << ", ";
    }
    time_s << sample_time_s(r) << ", ";
  }

  const std::filesystem::path script = output_dir_ / "check_xarray.py";
  std::ofstream(script) << "followed_id = " << followed_id << "\nexpected_chainage = [" << chainage_m.str()
                        << "]\nexpected_time_s = [" << time_s.str() << "]\n"
                        << R"(import sys
import numpy as np
import xarray as xr
with xr.open_dataset(sys.argv[1], decode_cf=True) as ds:
    assert ds.attrs["featureType"] == "trajectory", ds.attrs
    assert dict(ds.sizes) == {"obs": 15, "trajectory": 7}, dict(ds.sizes)
    assert ds.time.dtype.kind == "M", ds.time.dtype
    assert ds.trajectory.dtype == np.int64, ds.trajectory.dtype
    for name in ("velocity", "water_depth", "volume", "bed_elevation"):
        assert "time" in ds[name].coords and "chainage" in ds[name].coords, (name, list(ds[name].coords))
    index = int(np.flatnonzero(ds.trajectory.values == followed_id)[0])
    track = ds.isel(obs=np.flatnonzero(ds.trajectory_index.values == index))
    assert track.sizes["obs"] == 3, track.sizes
    assert np.array_equal(track.chainage.values, np.array(expected_chainage)), track.chainage.values
    start = np.datetime64("2024-05-01T06:00:00", "ns")
    expected_time = start + (np.array(expected_time_s) * 1e9).astype("timedelta64[ns]")
    assert np.array_equal(track.time.values, expected_time), track.time.values
    # Every particle's observations, grouped: 3 particles per record, each seen in at most 3 records.
    counts = np.bincount(ds.trajectory_index.values, minlength=ds.sizes["trajectory"])
    assert counts.tolist() == [3, 2, 1, 3, 3, 2, 1], counts
    assert ds.velocity.attrs["standard_name"] == "sea_water_x_velocity"
print("ok")
)";
  const swesph::testing::CommandOutcome python =
      swesph::testing::run_command("/usr/bin/python3 " + quoted(script) + " " + quoted(path));
  EXPECT_EQ(python.exit_code, 0) << python.output;
  EXPECT_EQ(python.output, "ok\n");
}

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(ParticleTrajectoryWriter, RefusesToOverwriteAnExistingFile) {
  const std::filesystem::path path = output_dir_ / "precious.nc";
  std::ofstream(path) << "results of a three-day run\n";
  const auto modified = std::filesystem::last_write_time(path);
  try {
    swesph::ParticleTrajectoryWriter writer(path, sample_metadata(), {}, /*overwrite=*/false);
    FAIL() << "an existing file must not be overwritten without overwrite = true";
  } catch (const OutputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("--overwrite"), std::string::npos) << message;
  }
  EXPECT_EQ(read_whole_file(path), "results of a three-day run\n");
  EXPECT_EQ(std::filesystem::last_write_time(path), modified);
}

TEST_F(ParticleTrajectoryWriter, ReplacesAnExistingFileWhenAskedTo) {
  const std::filesystem::path path = output_dir_ / "old.nc";
  std::ofstream(path) << "stale";
  {
    swesph::ParticleTrajectoryWriter writer(path, sample_metadata(), {}, /*overwrite=*/true);
    writer.write_record(0.0, sample_snapshot(0).view());
  }  // closed by the destructor
  const ReadOnlyNetcdfFile netcdf(path);
  ASSERT_EQ(netcdf.status, NC_NOERR) << nc_strerror(netcdf.status);
  expect_sample_records(netcdf, 1);
}

// With sync_every = 2, a writer killed after five records has synced four: all of them must read back intact.
// The fifth may or may not have reached the disk; nothing is asserted about it.
TEST_F(ParticleTrajectoryWriter, KilledWriterLeavesEverySyncedRecord) {
  const std::filesystem::path path = output_dir_ / "killed.nc";
  // The writer must still be open when the child dies: no destructor, no nc_close, no atexit.
  ASSERT_NO_FATAL_FAILURE(swesph::testing::run_in_child_until_sigkill([&] {
    swesph::WriterSettings settings;
    settings.sync_every = 2;
    swesph::ParticleTrajectoryWriter writer(path, sample_metadata(), settings, false);
    for (std::size_t r = 0; r < 5; ++r) writer.write_record(sample_time_s(r), sample_snapshot(r).view());
    ::raise(SIGKILL);
  }));

  const ReadOnlyNetcdfFile netcdf(path);
  ASSERT_EQ(netcdf.status, NC_NOERR) << nc_strerror(netcdf.status);
  expect_sample_records(netcdf, 4);
}

TEST_F(ParticleTrajectoryWriter, RejectsMismatchedColumnLengths) {
  const std::filesystem::path path = output_dir_ / "particles.nc";
  swesph::ParticleTrajectoryWriter writer(path, sample_metadata(), {}, false);
  writer.write_record(sample_time_s(0), sample_snapshot(0).view());
  for (const char* column : {"chainage", "velocity", "water_depth", "volume", "bed_elevation"}) {
    SampleSnapshot snapshot = sample_snapshot(1);
    std::vector<double>& values = column == std::string("chainage")      ? snapshot.chainage_m
                                  : column == std::string("velocity")    ? snapshot.velocity_m_per_s
                                  : column == std::string("water_depth") ? snapshot.depth_m
                                  : column == std::string("volume")      ? snapshot.volume
                                                                         : snapshot.bed_elevation_m;
    values.pop_back();
    try {
      writer.write_record(sample_time_s(1), snapshot.view());
      ADD_FAILURE() << "a short " << column << " column must be refused";
    } catch (const OutputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(std::string("'") + column + "'"), std::string::npos) << message;
      EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    }
  }
  EXPECT_EQ(writer.records_written(), 1u);
  writer.close();
  const ReadOnlyNetcdfFile netcdf(path);
  ASSERT_EQ(netcdf.status, NC_NOERR) << nc_strerror(netcdf.status);
  EXPECT_EQ(netcdf.dimension_length("obs"), 3u);
  EXPECT_EQ(netcdf.dimension_length("trajectory"), 3u);
}

TEST_F(ParticleTrajectoryWriter, RejectsBadIdsTimesAndValuesBeforeWritingAnything) {
  const std::filesystem::path path = output_dir_ / "particles.nc";
  swesph::ParticleTrajectoryWriter writer(path, sample_metadata(), {}, false);
  writer.write_record(sample_time_s(0), sample_snapshot(0).view());

  struct Case {
    const char* what;
    double time_s;
    SampleSnapshot snapshot;
  };
  std::vector<Case> cases;
  cases.push_back({"a zero id", sample_time_s(1), sample_snapshot(1)});
  cases.back().snapshot.id[1] = 0;
  cases.push_back({"a negative id", sample_time_s(1), sample_snapshot(1)});
  cases.back().snapshot.id[2] = -5;
  cases.push_back({"an id twice in one snapshot (the new one last)", sample_time_s(1), sample_snapshot(1)});
  cases.back().snapshot.id[2] = cases.back().snapshot.id[0];
  cases.push_back({"a time equal to the last record's", sample_time_s(0), sample_snapshot(1)});
  cases.push_back({"a time before the last record's", sample_time_s(0) - 1.0, sample_snapshot(1)});
  cases.push_back({"a NaN time", std::numeric_limits<double>::quiet_NaN(), sample_snapshot(1)});
  cases.push_back({"a NaN depth", sample_time_s(1), sample_snapshot(1)});
  cases.back().snapshot.depth_m[2] = std::numeric_limits<double>::quiet_NaN();
  cases.push_back({"an infinite chainage", sample_time_s(1), sample_snapshot(1)});
  cases.back().snapshot.chainage_m[0] = std::numeric_limits<double>::infinity();
  cases.push_back({"a velocity beyond float range", sample_time_s(1), sample_snapshot(1)});
  cases.back().snapshot.velocity_m_per_s[1] = 1e39;
  for (const Case& bad : cases) {
    EXPECT_THROW(writer.write_record(bad.time_s, bad.snapshot.view()), OutputError) << bad.what;
    EXPECT_EQ(writer.records_written(), 1u) << bad.what;
    EXPECT_EQ(writer.trajectories(), 3u) << bad.what;
  }
  writer.write_record(sample_time_s(1), sample_snapshot(1).view());  // the writer is still usable
  writer.close();

  const ReadOnlyNetcdfFile netcdf(path);
  ASSERT_EQ(netcdf.status, NC_NOERR) << nc_strerror(netcdf.status);
  EXPECT_EQ(netcdf.dimension_length("obs"), 6u);
  EXPECT_EQ(netcdf.dimension_length("trajectory"), 4u);
  expect_sample_records(netcdf, 2);
}

TEST_F(ParticleTrajectoryWriter, RefusesInvalidSettingsWithoutCreatingAFile) {
  const std::filesystem::path path = output_dir_ / "never.nc";
  swesph::WriterSettings no_sync;
  no_sync.sync_every = 0;
  EXPECT_THROW(swesph::ParticleTrajectoryWriter(path, sample_metadata(), no_sync, false), OutputError);
  swesph::WriterSettings too_deflated;
  too_deflated.deflate_level = 10;
  EXPECT_THROW(swesph::ParticleTrajectoryWriter(path, sample_metadata(), too_deflated, false), OutputError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
