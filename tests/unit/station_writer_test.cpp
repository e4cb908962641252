// Unit tests of the stations file (station_writer.hpp): read back with netCDF-C itself, opened by xarray as a CF
// timeSeries in a real /usr/bin/python3, its header checked with ncdump, synced records surviving a killed
// writer, and everything refused before a file is created.
#include "output/station_writer.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>
#include <signal.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "support/netcdf_read_back.hpp"
#include "support/process.hpp"
#include "support/scratch_directory_test.hpp"

// The suites are named for what they test (StationWriter.*), so the fixture takes that name here, outside
// namespace swesph, and the class itself is spelled swesph::StationWriter.
namespace {

using swesph::ExtraStationField;
using swesph::OutputError;
using swesph::PlacedPoints;
using swesph::ProfileFields;
using swesph::Station;
using swesph::testing::CommandOutcome;
using swesph::testing::quoted;
using swesph::testing::ReadOnlyNetcdfFile;
using swesph::testing::run_command;

class StationWriter : public swesph::testing::ScratchDirectoryTest {};

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr float fill = -9999.0f;

const std::vector<Station> sample_stations{{"upstream gauge", 1.5}, {"bridge", 4.0}, {"G3", 7.25}};
const std::vector<double> sample_times_s{0.0, 60.0, 150.5, 200.0, 260.0};
const std::vector<ExtraStationField> tracer_field{{"tracer_concentration", "tracer concentration", "kg m-3", ""}};

double bed_at(std::size_t station) { return 0.5 - 0.05 * static_cast<double>(station); }

// Station k is wet from record k - 1 on: G3 (k = 2) is dry in record 0. Depths are not representable in float,
// so the read-back checks the float rounding, not a lucky exact value.
ProfileFields sample_fields(std::size_t record) {
  ProfileFields fields;
  for (std::size_t k = 0; k < sample_stations.size(); ++k) {
    const double station = static_cast<double>(k), r = static_cast<double>(record);
    const bool wet = k <= record + 1;
    const double depth = 0.25 + 0.1 * station + 0.05 * r + 1.0 / 3.0;
    const double velocity = 0.8 - 0.6 * station + 0.1 * r;  // negative at G3: flow reversing
    fields.water_depth_m.push_back(wet ? depth : 0.0);
    fields.water_surface_elevation_m.push_back(wet ? depth + bed_at(k) : nan);
    fields.bed_elevation_m.push_back(bed_at(k));
    fields.velocity_m_per_s.push_back(wet ? velocity : nan);
    fields.discharge_m3_per_s.push_back(wet ? 2.0 * depth * velocity : nan);
    fields.wet.push_back(wet ? 1 : 0);
  }
  return fields;
}

std::vector<std::vector<double>> sample_tracer(std::size_t record) {
  const ProfileFields fields = sample_fields(record);
  std::vector<double> concentration;
  for (std::size_t k = 0; k < sample_stations.size(); ++k)
    concentration.push_back(fields.wet[k] == 1 ? 0.1 * static_cast<double>(k + 1) + 0.01 * static_cast<double>(record)
                                               : nan);
  return {concentration};
}

swesph::OutputMetadata sample_metadata() {
  swesph::OutputMetadata metadata;
  metadata.scene_name = "dam_break_dry";
  metadata.case_file = "/cases/dam_break_dry.toml";
  metadata.time_units = "seconds since 2021-07-14 00:00:00";
  return metadata;
}

// Somewhere in UTM zone 33N; the values only need to be finite and distinct.
PlacedPoints sample_placement() {
  PlacedPoints placement;
  for (const Station& station : sample_stations) {
    placement.x_m.push_back(500000.0 + 0.8 * station.chainage_m);
    placement.y_m.push_back(5000000.0 + 0.6 * station.chainage_m);
    placement.lon_deg.push_back(15.0 + 1e-5 * station.chainage_m);
    placement.lat_deg.push_back(45.1 + 1e-5 * station.chainage_m);
  }
  return placement;
}

// Stands in for georeference.cpp's define_crs_variable, which this worktree does not build: a grid mapping with
// enough attributes for a reader to recognise it.
swesph::VariableId define_test_crs(swesph::NetcdfFile& file) {
  const swesph::VariableId crs = file.define_variable("crs", NC_INT, std::span<const swesph::DimensionId>{});
  file.put_attribute(crs, "grid_mapping_name", "transverse_mercator");
  file.put_attribute(crs, "longitude_of_central_meridian", std::array{15.0});
  file.put_attribute(crs, "scale_factor_at_central_meridian", std::array{0.9996});
  file.put_attribute(crs, "false_easting", std::array{500000.0});
  file.put_attribute(crs, "false_northing", std::array{0.0});
  file.put_attribute(crs, "latitude_of_projection_origin", std::array{0.0});
  return crs;
}

// The station names, as a reader sees them: the char (station, name_strlen) variable, each name up to its NUL.
std::vector<std::string> station_names(const ReadOnlyNetcdfFile& netcdf) {
  const std::size_t count = netcdf.dimension_length("station"), length = netcdf.dimension_length("name_strlen");
  std::vector<char> text(count * length);
  EXPECT_EQ(nc_get_var_text(netcdf.ncid, netcdf.variable("station_name"), text.data()), NC_NOERR);
  std::vector<std::string> names;
  for (std::size_t k = 0; k < count; ++k) {
    const char* begin = text.data() + k * length;
    names.emplace_back(begin, std::find(begin, begin + length, '\0'));
  }
  return names;
}

// Every value of the first `records` sample records, as a reader sees them: floats, missing values filled.
void expect_sample_records(const ReadOnlyNetcdfFile& netcdf, std::size_t records, bool with_tracer) {
  const std::size_t n = sample_stations.size();
  EXPECT_EQ(netcdf.values<double>("time", records),
            std::vector<double>(sample_times_s.begin(), sample_times_s.begin() + static_cast<long>(records)));
  const std::vector<float> depth = netcdf.values<float>("water_depth", records * n);
  const std::vector<float> surface = netcdf.values<float>("water_surface_elevation", records * n);
  const std::vector<float> velocity = netcdf.values<float>("velocity", records * n);
  const std::vector<float> discharge = netcdf.values<float>("discharge", records * n);
  const std::vector<signed char> wet = netcdf.values<signed char>("wet", records * n);
  const std::vector<float> tracer =
      with_tracer ? netcdf.values<float>("tracer_concentration", records * n) : std::vector<float>(records * n);
  const auto as_stored = [](double value) { return std::isnan(value) ? fill : static_cast<float>(value); };
  for (std::size_t r = 0; r < records; ++r) {
    const ProfileFields expected = sample_fields(r);
    for (std::size_t k = 0; k < n; ++k) {
      SCOPED_TRACE("record " + std::to_string(r) + ", station " + std::to_string(k));
      const std::size_t at = r * n + k;  // (time, station): station varies fastest
      EXPECT_EQ(depth[at], as_stored(expected.water_depth_m[k]));
      EXPECT_EQ(surface[at], as_stored(expected.water_surface_elevation_m[k]));
      EXPECT_EQ(velocity[at], as_stored(expected.velocity_m_per_s[k]));
      EXPECT_EQ(discharge[at], as_stored(expected.discharge_m3_per_s[k]));
      EXPECT_EQ(wet[at], expected.wet[k]);
      if (with_tracer) {
        EXPECT_EQ(tracer[at], as_stored(sample_tracer(r)[0][k]));
      }
    }
  }
}

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_placed_sample_file(const std::filesystem::path& path, std::size_t records) {
  const PlacedPoints placement = sample_placement();
  swesph::StationWriter writer(path, sample_stations, &placement, define_test_crs, sample_metadata(), {}, false,
                               tracer_field);
  for (std::size_t r = 0; r < records; ++r) writer.write_record(sample_times_s[r], sample_fields(r), sample_tracer(r));
  writer.close();
}

TEST_F(StationWriter, ReadBackWithNetcdfCMatchesTheRecords) {
  const std::filesystem::path path = output_dir_ / "stations.nc";
  {
    swesph::StationWriter writer(path, sample_stations, nullptr, {}, sample_metadata(), {}, false, tracer_field);
    for (std::size_t r = 0; r < 3; ++r) {
      writer.write_record(sample_times_s[r], sample_fields(r), sample_tracer(r));
      EXPECT_EQ(writer.records_written(), r + 1);
    }
  }  // closed by the destructor

  const ReadOnlyNetcdfFile netcdf(path);
  ASSERT_EQ(netcdf.status, NC_NOERR) << nc_strerror(netcdf.status);
  EXPECT_EQ(netcdf.dimension_length("time"), 3u);
  EXPECT_EQ(netcdf.dimension_length("station"), 3u);
  EXPECT_EQ(netcdf.dimension_length("name_strlen"), std::string("upstream gauge").size());
  int unlimited_count = 0;
  int unlimited_ids[NC_MAX_DIMS];
  ASSERT_EQ(nc_inq_unlimdims(netcdf.ncid, &unlimited_count, unlimited_ids), NC_NOERR);
  ASSERT_EQ(unlimited_count, 1);
  char unlimited_name[NC_MAX_NAME + 1] = {};
  ASSERT_EQ(nc_inq_dimname(netcdf.ncid, unlimited_ids[0], unlimited_name), NC_NOERR);
  EXPECT_STREQ(unlimited_name, "time");

  EXPECT_EQ(station_names(netcdf), (std::vector<std::string>{"upstream gauge", "bridge", "G3"}));
  EXPECT_EQ(netcdf.values<double>("chainage", 3), (std::vector<double>{1.5, 4.0, 7.25}));
  expect_sample_records(netcdf, 3, /*with_tracer=*/true);

  EXPECT_EQ(netcdf.text_attribute(nullptr, "featureType"), "timeSeries");
  EXPECT_EQ(netcdf.text_attribute(nullptr, "Conventions"), "CF-1.8");
  EXPECT_EQ(netcdf.text_attribute("station_name", "cf_role"), "timeseries_id");
  EXPECT_EQ(netcdf.text_attribute("time", "units"), "seconds since 2021-07-14 00:00:00");
  for (const char* name :
       {"water_depth", "water_surface_elevation", "velocity", "discharge", "wet", "tracer_concentration"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(netcdf.text_attribute(name, "coordinates"), "time chainage station_name");
    EXPECT_EQ(netcdf.text_attribute(name, "grid_mapping"), "(absent)");
  }
  EXPECT_EQ(netcdf.text_attribute("tracer_concentration", "units"), "kg m-3");
  EXPECT_EQ(netcdf.text_attribute("tracer_concentration", "standard_name"), "(absent)");
  int x_variable = -1;
  EXPECT_EQ(nc_inq_varid(netcdf.ncid, "x", &x_variable), NC_ENOTVAR) << "a local channel has no x/y";
}

TEST_F(StationWriter, XarrayOpensItAsTimeSeriesAndSelectsAStationByName) {
  if (!swesph::testing::python_has_xarray()) GTEST_SKIP() << "/usr/bin/python3 lacks xarray or netCDF4";
  const std::filesystem::path path = output_dir_ / "stations_xarray.nc";
  write_placed_sample_file(path, 3);

  // The checks run as a script file: no shell quoting of the Python source.
  const std::filesystem::path script = output_dir_ / "check_stations.py";
  std::ofstream(script) << R"(import sys
import numpy as np
import xarray as xr
with xr.open_dataset(sys.argv[1], decode_cf=True) as ds:
    assert ds.attrs["featureType"] == "timeSeries", ds.attrs
    assert ds.time.dtype.kind == "M", ds.time.dtype
    start = np.datetime64("2021-07-14T00:00:00", "ns")
    expected = start + (np.array([0.0, 60.0, 150.5]) * 1e9).astype("timedelta64[ns]")
    assert (ds.time.values == expected).all(), ds.time.values
    assert [str(name) for name in ds.station_name.values] == ["upstream gauge", "bridge", "G3"], ds.station_name
    for coordinate in ["station_name", "chainage", "lon", "lat", "x", "y"]:
        assert coordinate in ds.water_depth.coords, (coordinate, ds.water_depth.coords)
    assert ds.water_depth.attrs["grid_mapping"] == "crs", ds.water_depth.attrs
    by_name = ds.set_xindex("station_name")
    bridge = by_name.sel(station_name="bridge")
    assert bridge.chainage.item() == 4.0
    depth = bridge.water_depth.sel(time=start + np.timedelta64(60, "s")).item()
    assert abs(depth - (0.25 + 0.1 + 0.05 + 1.0 / 3.0)) < 1e-6, depth
    g3 = by_name.sel(station_name="G3").isel(time=0)  # dry in the first record
    assert g3.water_depth.item() == 0.0
    assert np.isnan(g3.velocity.item()) and np.isnan(g3.discharge.item())
    assert np.isnan(g3.water_surface_elevation.item()) and np.isnan(g3.tracer_concentration.item())
    assert int(g3.wet) == 0 and ds.wet.dtype == np.int8, ds.wet.dtype
    assert abs(by_name.sel(station_name="G3").isel(time=1).velocity.item() - (0.8 - 1.2 + 0.1)) < 1e-6
    assert ds.tracer_concentration.attrs["units"] == "kg m-3"
print("ok")
)";
  const CommandOutcome python = run_command("/usr/bin/python3 " + quoted(script) + " " + quoted(path));
  EXPECT_EQ(python.exit_code, 0) << python.output;
  EXPECT_EQ(python.output, "ok\n");
}

TEST_F(StationWriter, HeaderFollowsTheOrthogonalTimeSeriesForm) {
  if (!swesph::testing::has_program("ncdump")) GTEST_SKIP() << "ncdump (netcdf-bin) not installed";
  const std::filesystem::path path = output_dir_ / "header.nc";
  write_placed_sample_file(path, 2);
  const CommandOutcome ncdump = run_command("ncdump -h " + quoted(path));
  ASSERT_EQ(ncdump.exit_code, 0) << ncdump.output;
  const std::string& header = ncdump.output;
  for (const char* line : {
           "time = UNLIMITED ; // (2 currently)",
           "station = 3 ;",
           "name_strlen = 14 ;",
           "char station_name(station, name_strlen) ;",
           "station_name:cf_role = \"timeseries_id\" ;",
           "double chainage(station) ;",
           "chainage:long_name = \"distance along channel centreline from upstream boundary\" ;",
           "double x(station) ;",
           "x:standard_name = \"projection_x_coordinate\" ;",
           "x:grid_mapping = \"crs\" ;",
           "y:standard_name = \"projection_y_coordinate\" ;",
           "lon:units = \"degrees_east\" ;",
           "lat:units = \"degrees_north\" ;",
           "int crs ;",
           "time:axis = \"T\" ;",
           "time:calendar = \"standard\" ;",
           "float water_depth(time, station) ;",
           "water_depth:_FillValue = -9999.f ;",
           "water_depth:standard_name = \"sea_floor_depth_below_sea_surface\" ;",
           "water_depth:cell_methods = \"time: point\" ;",
           "water_depth:coordinates = \"time chainage station_name lon lat x y\" ;",
           "water_depth:grid_mapping = \"crs\" ;",
           "water_surface_elevation:standard_name = \"water_surface_height_above_reference_datum\" ;",
           "velocity:standard_name = \"sea_water_x_velocity\" ;",
           "velocity:comment = \"positive downstream (in the direction of increasing chainage)\" ;",
           "discharge:standard_name = \"water_volume_transport_in_river_channel\" ;",
           "discharge:units = \"m3 s-1\" ;",
           "byte wet(time, station) ;",
           "wet:flag_values = 0b, 1b ;",
           "wet:flag_meanings = \"dry wet\" ;",
           "float tracer_concentration(time, station) ;",
           ":featureType = \"timeSeries\" ;",
           ":Conventions = \"CF-1.8\" ;",
       }) {
    EXPECT_NE(header.find(line), std::string::npos) << "missing: " << line << "\n" << header;
  }
  for (const char* absent : {"wet:_FillValue", "chainage:_FillValue", "time:_FillValue", "x:_FillValue",
                             "lon:_FillValue", "station_name:_FillValue"}) {
    EXPECT_EQ(header.find(absent), std::string::npos) << "unexpected: " << absent << "\n" << header;
  }
}

TEST_F(StationWriter, RefusesToOverwrite) {
  const std::filesystem::path path = output_dir_ / "precious.nc";
  std::ofstream(path) << "gauges of a three-day run\n";
  const auto modified = std::filesystem::last_write_time(path);
  try {
    swesph::StationWriter writer(path, sample_stations, nullptr, {}, sample_metadata(), {}, /*overwrite=*/false);
    FAIL() << "an existing file must not be overwritten without overwrite = true";
  } catch (const OutputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("--overwrite"), std::string::npos) << message;
  }
  EXPECT_EQ(read_whole_file(path), "gauges of a three-day run\n");
  EXPECT_EQ(std::filesystem::last_write_time(path), modified);

  {
    swesph::StationWriter writer(path, sample_stations, nullptr, {}, sample_metadata(), {}, /*overwrite=*/true);
    writer.write_record(0.0, sample_fields(0));
  }
  const ReadOnlyNetcdfFile netcdf(path);
  ASSERT_EQ(netcdf.status, NC_NOERR) << nc_strerror(netcdf.status);
  EXPECT_EQ(netcdf.dimension_length("time"), 1u);
}

// With sync_every = 2 the writer syncs after records 2 and 4; killed after record 5, the file keeps at least the
// four synced records, readable and intact.
TEST_F(StationWriter, KilledWriterKeepsSyncedRecords) {
  const std::filesystem::path path = output_dir_ / "killed.nc";
  // The writer must still be open when the child dies: no destructor, no nc_close, no atexit.
  ASSERT_NO_FATAL_FAILURE(swesph::testing::run_in_child_until_sigkill([&] {
    swesph::WriterSettings settings;
    settings.sync_every = 2;
    swesph::StationWriter writer(path, sample_stations, nullptr, {}, sample_metadata(), settings, false, tracer_field);
    for (std::size_t r = 0; r < 5; ++r) writer.write_record(sample_times_s[r], sample_fields(r), sample_tracer(r));
    ::raise(SIGKILL);
  }));

  const ReadOnlyNetcdfFile netcdf(path);
  ASSERT_EQ(netcdf.status, NC_NOERR) << nc_strerror(netcdf.status);
  const std::size_t records = netcdf.dimension_length("time");
  EXPECT_GE(records, 4u);
  EXPECT_LE(records, 5u);
  expect_sample_records(netcdf, 4, /*with_tracer=*/true);
}

TEST_F(StationWriter, RejectsBadStationsWithoutCreatingAFile) {
  const std::filesystem::path path = output_dir_ / "never.nc";
  const auto expect_refused = [&](const std::vector<Station>& stations, const PlacedPoints* placement,
                                  std::span<const ExtraStationField> extra, const char* why) {
    SCOPED_TRACE(why);
    EXPECT_THROW(swesph::StationWriter(path, stations, placement, {}, sample_metadata(), {}, false, extra),
                 OutputError);
    EXPECT_FALSE(std::filesystem::exists(path));
  };
  expect_refused({}, nullptr, {}, "no stations");
  expect_refused({{"a", 1.0}, {"a", 2.0}}, nullptr, {}, "duplicate name");
  expect_refused({{"", 1.0}}, nullptr, {}, "empty name");
  expect_refused({{"M\xC3\xBChle", 1.0}}, nullptr, {}, "non-ASCII name");
  expect_refused({{"tab\there", 1.0}}, nullptr, {}, "control character");
  expect_refused({{"a", nan}}, nullptr, {}, "chainage not finite");
  PlacedPoints short_placement = sample_placement();
  short_placement.x_m.pop_back();
  expect_refused(sample_stations, &short_placement, {}, "placement size");
  PlacedPoints half_geographic = sample_placement();
  half_geographic.lat_deg.clear();
  expect_refused(sample_stations, &half_geographic, {}, "lon without lat");
  const std::vector<ExtraStationField> clashing{{"water_depth", "depth again", "m", ""}};
  expect_refused(sample_stations, nullptr, clashing, "extra field named like a schema variable");
  const std::vector<ExtraStationField> badly_named{{"2nd tracer", "tracer", "1", ""}};
  expect_refused(sample_stations, nullptr, badly_named, "extra field name not a CF name");

  EXPECT_THROW(swesph::StationWriter(path, sample_stations, nullptr, define_test_crs, sample_metadata(), {}, false),
               OutputError)
      << "a CRS without coordinates";
  EXPECT_FALSE(std::filesystem::exists(path));
}

// A header that fails half way (here: the CRS callback throws) leaves no half-made file to block the rerun.
TEST_F(StationWriter, FailedHeaderRemovesTheNewFile) {
  const std::filesystem::path path = output_dir_ / "half.nc";
  const PlacedPoints placement = sample_placement();
  const swesph::DefineCrsVariable unknown_crs = [](swesph::NetcdfFile&) -> swesph::VariableId {
    throw std::runtime_error("EPSG:99999 is not in PROJ's database");
  };
  EXPECT_THROW(swesph::StationWriter(path, sample_stations, &placement, unknown_crs, sample_metadata(), {}, false),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST_F(StationWriter, RejectsInconsistentRecordsWritingNothing) {
  const std::filesystem::path path = output_dir_ / "stations.nc";
  {
    swesph::StationWriter writer(path, sample_stations, nullptr, {}, sample_metadata(), {}, false, tracer_field);
    writer.write_record(sample_times_s[0], sample_fields(0), sample_tracer(0));

    ProfileFields short_record = sample_fields(1);
    short_record.discharge_m3_per_s.pop_back();
    EXPECT_THROW(writer.write_record(sample_times_s[1], short_record, sample_tracer(1)), OutputError);
    ProfileFields infinite = sample_fields(1);
    infinite.velocity_m_per_s[0] = std::numeric_limits<double>::infinity();
    EXPECT_THROW(writer.write_record(sample_times_s[1], infinite, sample_tracer(1)), OutputError);
    ProfileFields bad_flag = sample_fields(1);
    bad_flag.wet[1] = 2;
    EXPECT_THROW(writer.write_record(sample_times_s[1], bad_flag, sample_tracer(1)), OutputError);
    EXPECT_THROW(writer.write_record(sample_times_s[1], sample_fields(1)), OutputError) << "tracer missing";
    std::vector<std::vector<double>> short_tracer = sample_tracer(1);
    short_tracer[0].pop_back();
    EXPECT_THROW(writer.write_record(sample_times_s[1], sample_fields(1), short_tracer), OutputError);
    EXPECT_THROW(writer.write_record(sample_times_s[0], sample_fields(1), sample_tracer(1)), OutputError)
        << "time must advance";
    EXPECT_THROW(writer.write_record(nan, sample_fields(1), sample_tracer(1)), OutputError);
    EXPECT_EQ(writer.records_written(), 1u);
    writer.close();
  }
  const ReadOnlyNetcdfFile netcdf(path);
  ASSERT_EQ(netcdf.status, NC_NOERR) << nc_strerror(netcdf.status);
  EXPECT_EQ(netcdf.dimension_length("time"), 1u);
  expect_sample_records(netcdf, 1, /*with_tracer=*/true);
}

}  // namespace
