// Unit tests of the flood envelope (flood_envelope.hpp): maxima, their times and the arrival time accumulated from
// samples, and the envelope file: written whole through a renamed partial file, never over an existing file
// without overwrite, read back with netCDF-C and decoded by xarray in a real /usr/bin/python3.
#include "output/flood_envelope.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/netcdf_read_back.hpp"
#include "support/process.hpp"
#include "support/scratch_directory_test.hpp"

namespace {

using swesph::FloodEnvelope;
using swesph::OutputError;
using swesph::ProfileFields;
using swesph::Station;
using swesph::testing::quoted;

class EnvelopeFile : public swesph::testing::ScratchDirectoryTest {};

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// One sample over points with these depths (0: dry) and velocities; the bed is 1 m everywhere, and the other
// fields follow from depth as interpolate_profile gives them.
ProfileFields sample(std::vector<double> depth_m, std::vector<double> velocity_m_per_s) {
  ProfileFields fields;
  for (std::size_t i = 0; i < depth_m.size(); ++i) {
    const bool wet = depth_m[i] > 0.0;
    fields.water_depth_m.push_back(depth_m[i]);
    fields.water_surface_elevation_m.push_back(wet ? 1.0 + depth_m[i] : nan);
    fields.bed_elevation_m.push_back(1.0);
    fields.velocity_m_per_s.push_back(wet ? velocity_m_per_s[i] : nan);
    fields.discharge_m3_per_s.push_back(wet ? depth_m[i] * velocity_m_per_s[i] : nan);
    fields.wet.push_back(wet ? 1 : 0);
  }
  return fields;
}

TEST(FloodEnvelope, TracksMaximumAndItsTime) {
  FloodEnvelope envelope(2, 0.05);
  envelope.add(0.0, sample({0.2, 0.1}, {0.5, -0.1}));
  envelope.add(10.0, sample({0.6, 0.4}, {1.5, -2.5}));  // point 1 flows upstream fastest here
  envelope.add(20.0, sample({0.3, 0.4}, {-1.0, 0.3}));  // point 1 ties its maximum: the first time is kept
  envelope.add(30.0, sample({0.1, 0.2}, {0.2, 0.1}));

  EXPECT_EQ(envelope.samples(), 4u);
  EXPECT_EQ(envelope.first_sample_time_s(), 0.0);
  EXPECT_EQ(envelope.last_sample_time_s(), 30.0);
  EXPECT_EQ(envelope.max_water_depth_m(), (std::vector<double>{0.6, 0.4}));
  EXPECT_EQ(envelope.time_of_max_water_depth_s(), (std::vector<double>{10.0, 10.0}));
  EXPECT_EQ(envelope.max_speed_m_per_s(), (std::vector<double>{1.5, 2.5}));  // |velocity|, either direction
  EXPECT_EQ(envelope.max_water_surface_elevation_m(), (std::vector<double>{1.6, 1.4}));
}

TEST(FloodEnvelope, ArrivalIsFirstTimeDepthReachesThreshold) {
  FloodEnvelope envelope(3, 0.25);
  envelope.add(0.0, sample({0.0, 0.0, 0.3}, {0.0, 0.0, 0.1}));   // point 2 wet from the start
  envelope.add(5.0, sample({0.1, 0.0, 0.3}, {1.0, 0.0, 0.1}));   // point 0 wet, below the threshold
  envelope.add(7.5, sample({0.25, 0.2, 0.3}, {1.0, 1.0, 0.1}));  // point 0 reaches it exactly: arrived
  envelope.add(9.0, sample({0.1, 0.3, 0.0}, {1.0, 1.0, 0.0}));   // point 0 recedes, point 1 arrives
  envelope.add(12.0, sample({0.5, 0.3, 0.4}, {1.0, 1.0, 0.1}));  // a second wave does not move an arrival

  EXPECT_EQ(envelope.arrival_time_s(), (std::vector<double>{7.5, 9.0, 0.0}));
  EXPECT_EQ(envelope.arrival_depth_m(), 0.25);
}

TEST(FloodEnvelope, NeverWetPointHasNoArrival) {
  FloodEnvelope envelope(2, 0.05);
  envelope.add(1.0, sample({0.0, 0.0}, {0.0, 0.0}));
  envelope.add(2.0, sample({0.0, 0.01}, {0.0, 0.4}));  // point 1: a film, below the threshold
  envelope.add(3.0, sample({0.0, 0.0}, {0.0, 0.0}));

  // Point 0 stayed dry: depth 0 at most, and nothing else has a value.
  EXPECT_EQ(envelope.max_water_depth_m()[0], 0.0);
  EXPECT_TRUE(std::isnan(envelope.time_of_max_water_depth_s()[0]));
  EXPECT_TRUE(std::isnan(envelope.max_speed_m_per_s()[0]));
  EXPECT_TRUE(std::isnan(envelope.max_water_surface_elevation_m()[0]));
  EXPECT_TRUE(std::isnan(envelope.arrival_time_s()[0]));
  // Point 1 was wet but never reached the threshold: a maximum and its time, no arrival.
  EXPECT_EQ(envelope.max_water_depth_m()[1], 0.01);
  EXPECT_EQ(envelope.time_of_max_water_depth_s()[1], 2.0);
  EXPECT_EQ(envelope.max_speed_m_per_s()[1], 0.4);
  EXPECT_TRUE(std::isnan(envelope.arrival_time_s()[1]));
}

TEST(FloodEnvelope, RefusesBadSamplesWithoutTakingThem) {
  EXPECT_THROW(FloodEnvelope(3, 0.0), std::invalid_argument);
  EXPECT_THROW(FloodEnvelope(3, nan), std::invalid_argument);

  FloodEnvelope envelope(2, 0.05);
  envelope.add(1.0, sample({0.1, 0.2}, {0.0, 0.0}));
  EXPECT_THROW(envelope.add(2.0, sample({0.1, 0.2, 0.3}, {0.0, 0.0, 0.0})), std::invalid_argument);
  EXPECT_THROW(envelope.add(1.0, sample({0.9, 0.9}, {0.0, 0.0})), std::invalid_argument) << "time must advance";
  EXPECT_THROW(envelope.add(nan, sample({0.9, 0.9}, {0.0, 0.0})), std::invalid_argument);
  EXPECT_EQ(envelope.samples(), 1u);
  EXPECT_EQ(envelope.max_water_depth_m(), (std::vector<double>{0.1, 0.2}));
}

// ---------------------------------------------------------------------------------------------------------------
// The file

const std::vector<double> node_chainage_m{0.0, 5.0, 10.0};
const std::vector<Station> stations{{"weir", 2.5}, {"town bridge", 9.0}};

// Nodes: 0 floods at 10 s, 1 at 20 s, 2 stays dry. Stations: the weir floods at 10 s, the bridge stays dry.
FloodEnvelope node_envelope() {
  FloodEnvelope envelope(3, 0.05);
  envelope.add(0.0, sample({0.01, 0.0, 0.0}, {0.1, 0.0, 0.0}));
  envelope.add(10.0, sample({0.5, 0.02, 0.0}, {1.2, 0.6, 0.0}));
  envelope.add(20.0, sample({0.3, 0.4, 0.0}, {0.9, -1.1, 0.0}));
  return envelope;
}
FloodEnvelope station_envelope() {
  FloodEnvelope envelope(2, 0.05);
  envelope.add(0.0, sample({0.0, 0.0}, {0.0, 0.0}));
  envelope.add(10.0, sample({0.45, 0.0}, {1.1, 0.0}));
  envelope.add(20.0, sample({0.35, 0.0}, {0.8, 0.0}));
  return envelope;
}

swesph::OutputMetadata sample_metadata() {
  swesph::OutputMetadata metadata;
  metadata.scene_name = "dam_break_dry";
  metadata.time_units = "seconds since 2021-07-14 00:00:00";
  return metadata;
}

void write_sample_envelope(const std::filesystem::path& path, bool overwrite) {
  const FloodEnvelope nodes = node_envelope(), at_stations = station_envelope();
  swesph::write_envelope_file(path, node_chainage_m, nodes, stations, &at_stations, {}, sample_metadata(), {},
                              overwrite);
}

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(EnvelopeFile, WrittenWholeByRenameAndRefusesToOverwrite) {
  const std::filesystem::path path = output_dir_ / "envelope.nc";
  std::filesystem::path partial = path;
  partial += ".partial";
  std::ofstream(partial) << "left by a killed run\n";  // a stale partial file is replaced, not an obstacle

  write_sample_envelope(path, /*overwrite=*/false);
  EXPECT_FALSE(std::filesystem::exists(partial));
  ASSERT_TRUE(std::filesystem::exists(path));

  swesph::testing::ReadOnlyNetcdfFile netcdf(path);
  ASSERT_EQ(netcdf.status, NC_NOERR) << nc_strerror(netcdf.status);
  // Floats read back as the float nearest each maximum; times are double and exact; fill where there is no value.
  const std::vector<double> max_depth = netcdf.values<double>("max_water_depth", 3);
  EXPECT_EQ(max_depth, (std::vector<double>{static_cast<float>(0.5), static_cast<float>(0.4), 0.0}));
  EXPECT_EQ(netcdf.values<double>("time_of_max_water_depth", 3), (std::vector<double>{10.0, 20.0, -9999.0}));
  EXPECT_EQ(netcdf.values<double>("arrival_time", 3), (std::vector<double>{10.0, 20.0, -9999.0}));
  EXPECT_EQ(netcdf.values<double>("max_speed", 3),
            (std::vector<double>{static_cast<float>(1.2), static_cast<float>(1.1), -9999.0}));
  EXPECT_EQ(netcdf.values<double>("station_arrival_time", 2), (std::vector<double>{10.0, -9999.0}));
  EXPECT_EQ(netcdf.values<double>("time_bounds", 2), (std::vector<double>{0.0, 20.0}));
  EXPECT_EQ(netcdf.text_attribute(nullptr, "Conventions"), "CF-1.8");
  EXPECT_EQ(netcdf.text_attribute(nullptr, "featureType"), "(absent)");
  EXPECT_EQ(netcdf.text_attribute("max_water_depth", "cell_methods"), "time: maximum");
  EXPECT_EQ(netcdf.text_attribute("arrival_time", "units"), "seconds since 2021-07-14 00:00:00");
  EXPECT_NE(netcdf.text_attribute("arrival_time", "comment").find("0.05 m"), std::string::npos);
  ASSERT_EQ(netcdf.close(), NC_NOERR);

  const std::string written = read_whole_file(path);
  const auto modified = std::filesystem::last_write_time(path);
  try {
    write_sample_envelope(path, /*overwrite=*/false);
    FAIL() << "an existing envelope file must not be overwritten without overwrite = true";
  } catch (const OutputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("--overwrite"), std::string::npos) << message;
  }
  EXPECT_EQ(read_whole_file(path), written);
  EXPECT_EQ(std::filesystem::last_write_time(path), modified);
  EXPECT_FALSE(std::filesystem::exists(partial));

  std::ofstream(path, std::ios::trunc) << "stale";
  write_sample_envelope(path, /*overwrite=*/true);
  EXPECT_NE(read_whole_file(path), "stale");
  EXPECT_FALSE(std::filesystem::exists(partial));
}

// A write that fails half way (here: the CRS callback throws) leaves neither the partial file nor the target.
TEST_F(EnvelopeFile, FailedWriteLeavesNothingBehind) {
  const std::filesystem::path path = output_dir_ / "envelope.nc";
  const FloodEnvelope nodes = node_envelope();
  swesph::PlacedPoints placement;
  placement.x_m = node_chainage_m;
  placement.y_m = {0.0, 0.0, 0.0};
  swesph::EnvelopePlacement placed;
  placed.nodes = &placement;
  placed.define_crs = [](swesph::NetcdfFile&) -> swesph::VariableId {
    throw std::runtime_error("EPSG:99999 is not in PROJ's database");
  };
  EXPECT_THROW(
      swesph::write_envelope_file(path, node_chainage_m, nodes, {}, nullptr, placed, sample_metadata(), {}, false),
      std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_empty(output_dir_));

  // Refused arguments touch nothing either.
  const std::vector<double> unordered{0.0, 10.0, 5.0};
  EXPECT_THROW(swesph::write_envelope_file(path, unordered, nodes, {}, nullptr, {}, sample_metadata(), {}, false),
               OutputError);
  const FloodEnvelope empty(3, 0.05);
  EXPECT_THROW(swesph::write_envelope_file(path, node_chainage_m, empty, {}, nullptr, {}, sample_metadata(), {}, false),
               OutputError);
  EXPECT_THROW(
      swesph::write_envelope_file(path, node_chainage_m, nodes, stations, nullptr, {}, sample_metadata(), {}, false),
      OutputError)
      << "stations without their envelope";
  EXPECT_TRUE(std::filesystem::is_empty(output_dir_));
}

TEST_F(EnvelopeFile, XarrayDecodesArrivalTimesAndSelectsAStation) {
  if (!swesph::testing::python_has_xarray()) GTEST_SKIP() << "/usr/bin/python3 lacks xarray or netCDF4";
  const std::filesystem::path path = output_dir_ / "envelope.nc";
  write_sample_envelope(path, false);
  const std::filesystem::path script = output_dir_ / "check_envelope.py";
  // xarray 2023.01 (Debian 12) warns "invalid value encountered in cast" when it decodes a masked (NaN) time to
  // NaT; the decoded value is right, and later xarray versions no longer warn, so the warning is not a failure.
  std::ofstream(script) << R"(import sys
import warnings
warnings.filterwarnings("ignore", "invalid value encountered in cast", RuntimeWarning)
import numpy as np
import xarray as xr
with xr.open_dataset(sys.argv[1]) as ds:
    start = np.datetime64("2021-07-14T00:00:00", "ns")
    assert ds.arrival_time.dtype.kind == "M", ds.arrival_time.dtype
    arrival = ds.arrival_time.values
    assert arrival[0] == start + np.timedelta64(10, "s") and arrival[1] == start + np.timedelta64(20, "s"), arrival
    assert np.isnat(arrival[2]), arrival
    assert np.isnat(ds.time_of_max_water_depth.sel(chainage=10.0).values)
    assert ds.max_water_depth.sel(chainage=10.0).item() == 0.0
    assert np.isnan(ds.max_speed.sel(chainage=10.0).item())
    assert abs(ds.max_water_surface_elevation.sel(chainage=0.0).item() - 1.5) < 1e-6
    assert ds.time.values == start + np.timedelta64(20, "s"), ds.time
    bridge = ds.set_xindex("station_name").sel(station_name="town bridge")
    assert np.isnat(bridge.station_arrival_time.values) and bridge.station_max_water_depth.item() == 0.0
    weir = ds.set_xindex("station_name").sel(station_name="weir")
    assert abs(weir.station_max_speed.item() - 1.1) < 1e-6 and weir.station_chainage.item() == 2.5
print("ok")
)";
  const swesph::testing::CommandOutcome python =
      swesph::testing::run_command("/usr/bin/python3 " + quoted(script) + " " + quoted(path));
  EXPECT_EQ(python.exit_code, 0) << python.output;
  EXPECT_EQ(python.output, "ok\n");
}

}  // namespace
