// Unit tests of the georeferencing: a CRS's CF grid-mapping description from PROJ (values checked against the
// EPSG definitions as `projinfo EPSG:<code>` prints them), projected x/y to WGS 84 lon/lat (expected values from
// `cs2cs` and the Ordnance Survey's worked example), chainage along a polyline centreline, and the netCDF `crs`
// variable as GDAL and OGR read it.
#include "output/georeference.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "support/netcdf_read_back.hpp"
#include "support/process.hpp"
#include "support/scratch_directory_test.hpp"

namespace {

using swesph::CoordinateReferenceSystem;
using swesph::describe_crs;
using swesph::GeoreferenceError;
using swesph::testing::CommandOutcome;
using swesph::testing::has_program;
using swesph::testing::quoted;
using swesph::testing::run_command;

// The text attribute's value, or "(absent)".
std::string text_attribute(const CoordinateReferenceSystem& crs, const std::string& name) {
  for (const auto& [attribute, value] : crs.text_attributes) {
    if (attribute == name) return value;
  }
  return "(absent)";
}

// The number attribute's values, empty if absent.
std::vector<double> number_attribute(const CoordinateReferenceSystem& crs, const std::string& name) {
  for (const auto& [attribute, values] : crs.number_attributes) {
    if (attribute == name) return values;
  }
  return {};
}

// The message of the GeoreferenceError that describe_crs throws, or "(no error)".
std::string describe_crs_error(const std::string& identifier) {
  try {
    describe_crs(identifier);
  } catch (const GeoreferenceError& error) {
    return error.what();
  }
  return "(no error)";
}

using Numbers = std::vector<double>;

TEST(DescribeCrs, UtmZone33NIsTransverseMercatorWithItsParameters) {
  const CoordinateReferenceSystem crs = describe_crs("EPSG:32633");
  EXPECT_EQ(crs.identifier, "EPSG:32633");
  EXPECT_EQ(crs.epsg_code, 32633);
  EXPECT_EQ(crs.name, "WGS 84 / UTM zone 33N");
  EXPECT_EQ(crs.wkt.rfind("PROJCRS[\"WGS 84 / UTM zone 33N\",", 0), 0u) << crs.wkt;
  EXPECT_EQ(crs.wkt.find('\n'), std::string::npos) << "single-line WKT expected";

  // The reference header that GDAL, QGIS and the CF checker accepted.
  EXPECT_EQ(text_attribute(crs, "grid_mapping_name"), "transverse_mercator");
  EXPECT_EQ(number_attribute(crs, "latitude_of_projection_origin"), Numbers{0.0});
  EXPECT_EQ(number_attribute(crs, "longitude_of_central_meridian"), Numbers{15.0});
  EXPECT_EQ(number_attribute(crs, "false_easting"), Numbers{500000.0});
  EXPECT_EQ(number_attribute(crs, "false_northing"), Numbers{0.0});
  EXPECT_EQ(number_attribute(crs, "scale_factor_at_central_meridian"), Numbers{0.9996});
  EXPECT_EQ(number_attribute(crs, "semi_major_axis"), Numbers{6378137.0});
  ASSERT_EQ(number_attribute(crs, "semi_minor_axis").size(), 1u);
  EXPECT_NEAR(number_attribute(crs, "semi_minor_axis")[0], 6356752.31424518, 1e-6);
  EXPECT_EQ(number_attribute(crs, "inverse_flattening"), Numbers{298.257223563});
  EXPECT_EQ(number_attribute(crs, "longitude_of_prime_meridian"), Numbers{0.0});
  EXPECT_EQ(text_attribute(crs, "reference_ellipsoid_name"), "WGS 84");
  EXPECT_EQ(text_attribute(crs, "prime_meridian_name"), "Greenwich");
  EXPECT_EQ(text_attribute(crs, "geographic_crs_name"), "WGS 84");
  EXPECT_EQ(text_attribute(crs, "horizontal_datum_name"), "World Geodetic System 1984 ensemble");
  EXPECT_EQ(text_attribute(crs, "projected_crs_name"), "WGS 84 / UTM zone 33N");
}

TEST(DescribeCrs, LowercaseBritishNationalGridIsTransverseMercatorOnAiry) {
  const CoordinateReferenceSystem crs = describe_crs("epsg:27700");
  EXPECT_EQ(crs.epsg_code, 27700);
  EXPECT_EQ(crs.name, "OSGB36 / British National Grid");
  EXPECT_EQ(text_attribute(crs, "grid_mapping_name"), "transverse_mercator");
  EXPECT_EQ(number_attribute(crs, "latitude_of_projection_origin"), Numbers{49.0});
  EXPECT_EQ(number_attribute(crs, "longitude_of_central_meridian"), Numbers{-2.0});
  EXPECT_EQ(number_attribute(crs, "scale_factor_at_central_meridian"), Numbers{0.9996012717});
  EXPECT_EQ(number_attribute(crs, "false_easting"), Numbers{400000.0});
  EXPECT_EQ(number_attribute(crs, "false_northing"), Numbers{-100000.0});
  EXPECT_EQ(text_attribute(crs, "reference_ellipsoid_name"), "Airy 1830");
  EXPECT_EQ(number_attribute(crs, "semi_major_axis"), Numbers{6377563.396});
  EXPECT_EQ(number_attribute(crs, "inverse_flattening"), Numbers{299.3249646});
  EXPECT_EQ(text_attribute(crs, "horizontal_datum_name"), "Ordnance Survey of Great Britain 1936");
}

TEST(DescribeCrs, Lambert93HasTwoStandardParallels) {
  const CoordinateReferenceSystem crs = describe_crs("EPSG:2154");
  EXPECT_EQ(text_attribute(crs, "grid_mapping_name"), "lambert_conformal_conic");
  EXPECT_EQ(number_attribute(crs, "standard_parallel"), (Numbers{49.0, 44.0}));
  EXPECT_EQ(number_attribute(crs, "longitude_of_central_meridian"), Numbers{3.0});
  EXPECT_EQ(number_attribute(crs, "latitude_of_projection_origin"), Numbers{46.5});
  EXPECT_EQ(number_attribute(crs, "false_easting"), Numbers{700000.0});
  EXPECT_EQ(number_attribute(crs, "false_northing"), Numbers{6600000.0});
  EXPECT_EQ(text_attribute(crs, "horizontal_datum_name"), "Reseau Geodesique Francais 1993 v1");
}

// NTF (Paris) / Lambert zone II gives its angles in grads from the Paris meridian; CF wants degrees.
TEST(DescribeCrs, LambertZoneTwoGradsBecomeDegrees) {
  const CoordinateReferenceSystem crs = describe_crs("EPSG:27572");
  EXPECT_EQ(text_attribute(crs, "grid_mapping_name"), "lambert_conformal_conic");
  EXPECT_EQ(number_attribute(crs, "standard_parallel"), Numbers{46.8});  // 52 grad
  EXPECT_EQ(number_attribute(crs, "latitude_of_projection_origin"), Numbers{46.8});
  EXPECT_EQ(number_attribute(crs, "longitude_of_central_meridian"), Numbers{0.0});
  EXPECT_EQ(number_attribute(crs, "scale_factor_at_projection_origin"), Numbers{0.99987742});
  EXPECT_EQ(number_attribute(crs, "false_easting"), Numbers{600000.0});
  EXPECT_EQ(number_attribute(crs, "false_northing"), Numbers{2200000.0});
  EXPECT_EQ(text_attribute(crs, "prime_meridian_name"), "Paris");
  ASSERT_EQ(number_attribute(crs, "longitude_of_prime_meridian").size(), 1u);
  EXPECT_NEAR(number_attribute(crs, "longitude_of_prime_meridian")[0], 2.5969213 * 0.9, 1e-12);
}

TEST(DescribeCrs, EuropeanLaeaIsLambertAzimuthalEqualArea) {
  const CoordinateReferenceSystem crs = describe_crs("EPSG:3035");
  EXPECT_EQ(text_attribute(crs, "grid_mapping_name"), "lambert_azimuthal_equal_area");
  EXPECT_EQ(number_attribute(crs, "longitude_of_projection_origin"), Numbers{10.0});
  EXPECT_EQ(number_attribute(crs, "latitude_of_projection_origin"), Numbers{52.0});
  EXPECT_EQ(number_attribute(crs, "false_easting"), Numbers{4321000.0});
  EXPECT_EQ(number_attribute(crs, "false_northing"), Numbers{3210000.0});
  EXPECT_EQ(text_attribute(crs, "horizontal_datum_name"), "European Terrestrial Reference System 1989 ensemble");
}

TEST(DescribeCrs, ConusAlbersHasTwoStandardParallels) {
  const CoordinateReferenceSystem crs = describe_crs("EPSG:5070");
  EXPECT_EQ(text_attribute(crs, "grid_mapping_name"), "albers_conical_equal_area");
  EXPECT_EQ(number_attribute(crs, "standard_parallel"), (Numbers{29.5, 45.5}));
  EXPECT_EQ(number_attribute(crs, "longitude_of_central_meridian"), Numbers{-96.0});
  EXPECT_EQ(number_attribute(crs, "latitude_of_projection_origin"), Numbers{23.0});
  EXPECT_EQ(number_attribute(crs, "false_easting"), Numbers{0.0});
  EXPECT_EQ(number_attribute(crs, "false_northing"), Numbers{0.0});
}

TEST(DescribeCrs, WorldMercatorHasAScaleFactor) {
  const CoordinateReferenceSystem crs = describe_crs("EPSG:3395");
  EXPECT_EQ(text_attribute(crs, "grid_mapping_name"), "mercator");
  EXPECT_EQ(number_attribute(crs, "longitude_of_projection_origin"), Numbers{0.0});
  EXPECT_EQ(number_attribute(crs, "scale_factor_at_projection_origin"), Numbers{1.0});
  EXPECT_TRUE(number_attribute(crs, "standard_parallel").empty());
}

TEST(DescribeCrs, UpsNorthIsPolarStereographicAtTheNorthPole) {
  const CoordinateReferenceSystem crs = describe_crs("EPSG:32661");
  EXPECT_EQ(text_attribute(crs, "grid_mapping_name"), "polar_stereographic");
  EXPECT_EQ(number_attribute(crs, "latitude_of_projection_origin"), Numbers{90.0});
  EXPECT_EQ(number_attribute(crs, "straight_vertical_longitude_from_pole"), Numbers{0.0});
  EXPECT_EQ(number_attribute(crs, "scale_factor_at_projection_origin"), Numbers{0.994});
  EXPECT_EQ(number_attribute(crs, "false_easting"), Numbers{2000000.0});
  EXPECT_EQ(number_attribute(crs, "false_northing"), Numbers{2000000.0});
}

TEST(DescribeCrs, AntarcticPolarStereographicTakesTheSouthPoleFromItsStandardParallel) {
  const CoordinateReferenceSystem crs = describe_crs("EPSG:3031");
  EXPECT_EQ(text_attribute(crs, "grid_mapping_name"), "polar_stereographic");
  EXPECT_EQ(number_attribute(crs, "standard_parallel"), Numbers{-71.0});
  EXPECT_EQ(number_attribute(crs, "latitude_of_projection_origin"), Numbers{-90.0});
  EXPECT_EQ(number_attribute(crs, "straight_vertical_longitude_from_pole"), Numbers{0.0});
}

TEST(DescribeCrs, GeographicCrsIsRejected) {
  const std::string message = describe_crs_error("EPSG:4326");
  EXPECT_NE(message.find("EPSG:4326"), std::string::npos) << message;
  EXPECT_NE(message.find("geographic"), std::string::npos) << message;
  EXPECT_NE(message.find("chainage needs metres"), std::string::npos) << message;
  EXPECT_NE(message.find("a projected CRS is required"), std::string::npos) << message;
  EXPECT_NE(message.find("UTM"), std::string::npos) << message;
}

TEST(DescribeCrs, FootBasedCrsIsRejected) {
  const std::string message = describe_crs_error("EPSG:2249");  // NAD83 / Massachusetts Mainland (ftUS)
  EXPECT_NE(message.find("US survey foot"), std::string::npos) << message;
  EXPECT_NE(message.find("metre axes is required"), std::string::npos) << message;
}

TEST(DescribeCrs, UnsupportedMethodIsNamedWithTheSupportedOnes) {
  const std::string message = describe_crs_error("EPSG:3857");
  EXPECT_NE(message.find("Popular Visualisation Pseudo Mercator"), std::string::npos) << message;
  EXPECT_NE(message.find("EPSG:1024"), std::string::npos) << message;
  EXPECT_NE(message.find("Transverse Mercator"), std::string::npos) << message;
  EXPECT_NE(message.find("Lambert Conic Conformal"), std::string::npos) << message;
}

TEST(DescribeCrs, UnknownCodeNamesIt) {
  const std::string message = describe_crs_error("EPSG:99999");
  EXPECT_NE(message.find("EPSG:99999"), std::string::npos) << message;
  EXPECT_NE(message.find("not in PROJ's database"), std::string::npos) << message;
  EXPECT_EQ(message.find("no reason given by PROJ"), std::string::npos) << "PROJ's own message expected: " << message;
}

TEST(DescribeCrs, MalformedIdentifierIsRejected) {
  for (const char* identifier : {"", "32633", "UTM33N", "EPSG:", "EPSG:32633x", "EPSG: 32633", "ESRI:102001"}) {
    const std::string message = describe_crs_error(identifier);
    EXPECT_NE(message.find("is not of the form EPSG:<code>"), std::string::npos) << identifier << ": " << message;
  }
}

using swesph::GeographicTransform;

TEST(GeographicTransform, UtmFalseOriginMapsToCentralMeridian) {
  const GeographicTransform transform("EPSG:32633");
  const auto [lon_deg, lat_deg] = transform.lon_lat(500000.0, 0.0);
  EXPECT_NEAR(lon_deg, 15.0, 1e-9);
  EXPECT_NEAR(lat_deg, 0.0, 1e-9);
}

// The Ordnance Survey's worked example ("A guide to coordinate systems in Great Britain", the Caister water
// tower): E 651409.903 m, N 313177.270 m is 52°39'27.2531"N 1°43'4.5177"E on OSGB36, which `cs2cs EPSG:27700
// EPSG:4277` reproduces. To WGS 84, `cs2cs -f %.10f EPSG:27700 EPSG:4326` (PROJ 9.1.1, no grids installed, so
// the 7-parameter "OSGB36 to WGS 84 (6)", stated good to 2 m) gives 52.6579785986 N, 1.7160519904 E.
TEST(GeographicTransform, BritishNationalGridKnownPoint) {
  const GeographicTransform transform("EPSG:27700");
  const auto [lon_deg, lat_deg] = transform.lon_lat(651409.903, 313177.270);
  // 5e-5 degrees is about 5 m: it admits the OSTN15 grid where a machine has it, and it is still far below the
  // OSGB36 to WGS 84 datum shift here (about 45 m north-south, 125 m east-west), so a missing shift would fail.
  constexpr double tolerance_deg = 5e-5;
  EXPECT_NEAR(lat_deg, 52.6579785986, tolerance_deg);
  EXPECT_NEAR(lon_deg, 1.7160519904, tolerance_deg);
  const double osgb36_lat_deg = 52.0 + 39.0 / 60.0 + 27.2531 / 3600.0;
  const double osgb36_lon_deg = 1.0 + 43.0 / 60.0 + 4.5177 / 3600.0;
  EXPECT_GT(std::abs(lon_deg - osgb36_lon_deg), 10.0 * tolerance_deg) << "the datum shift seems missing";
  EXPECT_GT(std::abs(lat_deg - osgb36_lat_deg), 4.0 * tolerance_deg) << "the datum shift seems missing";
}

// UPS North's EPSG definition is northing first; x is still the easting. cs2cs (authority order) gives
// N 1000000 m, E 2000000 m as 81.0106632645 N, 0 E.
TEST(GeographicTransform, NorthingFirstCrsStillTakesEastingAsX) {
  const GeographicTransform transform("EPSG:32661");
  const auto [lon_deg, lat_deg] = transform.lon_lat(2000000.0, 1000000.0);
  EXPECT_NEAR(lon_deg, 0.0, 1e-9);
  EXPECT_NEAR(lat_deg, 81.0106632645, 1e-9);
}

TEST(GeographicTransform, GeographicCrsIsRejected) {
  EXPECT_THROW(GeographicTransform("EPSG:4326"), GeoreferenceError);
  EXPECT_THROW(GeographicTransform("EPSG:99999"), GeoreferenceError);
}

TEST(GeographicTransform, PointOutsideTheProjectionIsAnError) {
  const GeographicTransform transform("EPSG:32633");
  try {
    transform.lon_lat(1e9, 0.0);
    FAIL() << "a point a million kilometres east of the zone was transformed";
  } catch (const GeoreferenceError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("EPSG:32633"), std::string::npos) << message;
    EXPECT_NE(message.find("1000000000"), std::string::npos) << message;
  }
}

TEST(GeographicTransform, ServesSeveralThreadsAtOnce) {
  const GeographicTransform transform("EPSG:32633");
  std::vector<double> worst_error_deg(4, 0.0);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < worst_error_deg.size(); ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 500; ++i) {
        const auto [lon_deg, lat_deg] = transform.lon_lat(500000.0, 0.0);
        worst_error_deg[t] = std::max({worst_error_deg[t], std::abs(lon_deg - 15.0), std::abs(lat_deg)});
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (const double error_deg : worst_error_deg) EXPECT_LT(error_deg, 1e-9);
}

using swesph::Centreline;

// The message of the std::invalid_argument the constructor throws, or "(no error)".
std::string centreline_error(std::vector<double> x_m, std::vector<double> y_m) {
  try {
    Centreline(std::move(x_m), std::move(y_m));
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(Centreline, ChainageAlongAnLShape) {
  // 3 m east, then 4 m north.
  const Centreline centreline({10.0, 13.0, 13.0}, {20.0, 20.0, 24.0});
  EXPECT_DOUBLE_EQ(centreline.length_m(), 7.0);
  using Point = std::pair<double, double>;
  EXPECT_EQ(centreline.point_at(0.0), (Point{10.0, 20.0}));
  EXPECT_EQ(centreline.point_at(1.5), (Point{11.5, 20.0}));
  EXPECT_EQ(centreline.point_at(3.0), (Point{13.0, 20.0}));  // the corner, exactly
  EXPECT_EQ(centreline.point_at(5.0), (Point{13.0, 22.0}));
  EXPECT_EQ(centreline.point_at(7.0), (Point{13.0, 24.0}));
  // Beyond the ends the end segments continue.
  EXPECT_EQ(centreline.point_at(-1.0), (Point{9.0, 20.0}));
  EXPECT_EQ(centreline.point_at(8.0), (Point{13.0, 25.0}));
}

TEST(Centreline, DiagonalSegmentIsMeasuredAlongItself) {
  const Centreline centreline({0.0, 3.0}, {0.0, 4.0});
  EXPECT_DOUBLE_EQ(centreline.length_m(), 5.0);
  const auto [x_m, y_m] = centreline.point_at(2.5);
  EXPECT_DOUBLE_EQ(x_m, 1.5);
  EXPECT_DOUBLE_EQ(y_m, 2.0);
}

TEST(Centreline, RejectsRepeatedVertex) {
  const std::string message = centreline_error({0.0, 1.0, 1.0, 2.0}, {0.0, 0.0, 0.0, 0.0});
  EXPECT_NE(message.find("vertex 3 of 4 repeats vertex 2"), std::string::npos) << message;
  EXPECT_NE(message.find("x = 1 m, y = 0 m"), std::string::npos) << message;
}

TEST(Centreline, RejectsNonFiniteVertex) {
  const std::string message = centreline_error({0.0, std::numeric_limits<double>::quiet_NaN()}, {0.0, 1.0});
  EXPECT_NE(message.find("vertex 2 of 2 is not finite"), std::string::npos) << message;
}

TEST(Centreline, RejectsFewerThanTwoVertices) {
  EXPECT_NE(centreline_error({1.0}, {1.0}).find("at least 2 vertices, has 1"), std::string::npos);
  EXPECT_NE(centreline_error({}, {}).find("at least 2 vertices, has 0"), std::string::npos);
}

TEST(Centreline, RejectsUnequalCoordinateCounts) {
  const std::string message = centreline_error({0.0, 1.0, 2.0}, {0.0, 1.0});
  EXPECT_NE(message.find("3 x values but 2 y values"), std::string::npos) << message;
}

TEST(Centreline, RejectsNonFiniteChainage) {
  const Centreline centreline({0.0, 1.0}, {0.0, 0.0});
  EXPECT_THROW(centreline.point_at(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

// The fixture takes the suite's name, which is the function's name in CamelCase.
class DefineCrsVariable : public swesph::testing::ScratchDirectoryTest {
 protected:
  // A 2 x 2 raster `height(y, x)` with grid_mapping = "crs" and x/y coordinate variables, which GDAL opens.
  std::filesystem::path write_raster_file(const CoordinateReferenceSystem& crs) {
    const std::filesystem::path path = output_dir_ / "crs.nc";
    swesph::NetcdfFile file = swesph::NetcdfFile::create(path, swesph::NetcdfFile::CreateMode::Overwrite);
    file.put_attribute(swesph::global_attributes, "Conventions", "CF-1.8");
    swesph::define_crs_variable(file, crs);
    const swesph::DimensionId y_dimension = file.define_dimension("y", 2);
    const swesph::DimensionId x_dimension = file.define_dimension("x", 2);
    const std::array<swesph::DimensionId, 1> x_dimensions = {x_dimension};
    const std::array<swesph::DimensionId, 1> y_dimensions = {y_dimension};
    const std::array<swesph::DimensionId, 2> grid_dimensions = {y_dimension, x_dimension};
    const swesph::VariableId x = file.define_variable("x", NC_DOUBLE, x_dimensions);
    file.put_attribute(x, "standard_name", "projection_x_coordinate");
    file.put_attribute(x, "units", "m");
    const swesph::VariableId y = file.define_variable("y", NC_DOUBLE, y_dimensions);
    file.put_attribute(y, "standard_name", "projection_y_coordinate");
    file.put_attribute(y, "units", "m");
    const swesph::VariableId height = file.define_variable("height", NC_DOUBLE, grid_dimensions);
    file.put_attribute(height, "grid_mapping", "crs");
    file.put_attribute(height, "units", "m");
    file.end_definitions();
    const std::array<double, 2> x_values = {500000.0, 500010.0};
    const std::array<double, 2> y_values = {5000010.0, 5000000.0};
    const std::array<double, 4> heights = {1.0, 2.0, 3.0, 4.0};
    file.put_values(x, x_values);
    file.put_values(y, y_values);
    file.put_values(height, heights);
    file.close();
    return path;
  }
};

TEST_F(DefineCrsVariable, GdalReadsTheCrs) {
  if (!has_program("gdalsrsinfo")) GTEST_SKIP() << "gdalsrsinfo (gdal-bin) not installed";
  const std::filesystem::path path = write_raster_file(describe_crs("EPSG:32633"));
  // The NETCDF: prefix makes GDAL open the one data variable whatever else the file holds.
  const std::string dataset = "NETCDF:\"" + path.string() + "\":height";
  const CommandOutcome epsg = run_command("gdalsrsinfo -o epsg " + swesph::testing::quoted(dataset));
  ASSERT_EQ(epsg.exit_code, 0) << epsg.output;
  EXPECT_NE(epsg.output.find("EPSG:32633"), std::string::npos) << epsg.output;
  const CommandOutcome info = run_command("gdalinfo " + swesph::testing::quoted(dataset));
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("WGS 84 / UTM zone 33N"), std::string::npos) << info.output;
}

// A CF 1.8 line geometry (section 7.5) in the CRS, as OGR's netCDF driver reads it: one feature, a two-node line.
TEST_F(DefineCrsVariable, OgrReadsALineGeometryInTheCrs) {
  if (!has_program("ogrinfo")) GTEST_SKIP() << "ogrinfo (gdal-bin) not installed";
  const std::filesystem::path path = output_dir_ / "line.nc";
  {
    swesph::NetcdfFile file = swesph::NetcdfFile::create(path, swesph::NetcdfFile::CreateMode::Overwrite);
    file.put_attribute(swesph::global_attributes, "Conventions", "CF-1.8");
    swesph::define_crs_variable(file, describe_crs("EPSG:27700"));
    const std::array<swesph::DimensionId, 1> node_dimensions = {file.define_dimension("node", 2)};
    const std::array<swesph::DimensionId, 1> instance_dimensions = {file.define_dimension("instance", 1)};
    const swesph::VariableId x = file.define_variable("x", NC_DOUBLE, node_dimensions);
    file.put_attribute(x, "axis", "X");
    file.put_attribute(x, "units", "m");
    const swesph::VariableId y = file.define_variable("y", NC_DOUBLE, node_dimensions);
    file.put_attribute(y, "axis", "Y");
    file.put_attribute(y, "units", "m");
    const swesph::VariableId node_count = file.define_variable("node_count", NC_INT, instance_dimensions);
    const swesph::VariableId geometry = file.define_variable("centreline", NC_INT, {});
    file.put_attribute(geometry, "geometry_type", "line");
    file.put_attribute(geometry, "node_count", "node_count");
    file.put_attribute(geometry, "node_coordinates", "x y");
    file.put_attribute(geometry, "grid_mapping", "crs");
    const swesph::VariableId reach = file.define_variable("reach", NC_INT, instance_dimensions);
    file.put_attribute(reach, "geometry", "centreline");
    file.put_attribute(reach, "grid_mapping", "crs");
    file.end_definitions();
    const std::array<double, 2> x_values = {651409.903, 651509.903};
    const std::array<double, 2> y_values = {313177.270, 313277.270};
    const std::array<int, 1> node_counts = {2};
    const std::array<int, 1> reach_numbers = {1};
    file.put_values(x, x_values);
    file.put_values(y, y_values);
    file.put_values(node_count, node_counts);
    file.put_values(reach, reach_numbers);
    file.close();
  }
  const CommandOutcome info = run_command("ogrinfo -so -al " + quoted(path));
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("Geometry: Line String"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("Feature Count: 1"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("PROJCRS[\"OSGB36 / British National Grid\""), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("ID[\"EPSG\",27700]]"), std::string::npos) << info.output;
}

TEST_F(DefineCrsVariable, AttributesReadBackWithNetcdf) {
  const CoordinateReferenceSystem crs = describe_crs("EPSG:2154");
  const std::filesystem::path path = write_raster_file(crs);
  swesph::testing::ReadOnlyNetcdfFile netcdf(path);
  ASSERT_EQ(netcdf.status, NC_NOERR) << nc_strerror(netcdf.status);
  const int ncid = netcdf.ncid;
  int variable = -1;
  ASSERT_EQ(nc_inq_varid(ncid, "crs", &variable), NC_NOERR);
  nc_type type = NC_NAT;
  int dimension_count = -1;
  ASSERT_EQ(nc_inq_var(ncid, variable, nullptr, &type, &dimension_count, nullptr, nullptr), NC_NOERR);
  EXPECT_EQ(type, NC_INT);
  EXPECT_EQ(dimension_count, 0);

  std::size_t parallel_count = 0;
  ASSERT_EQ(nc_inq_attlen(ncid, variable, "standard_parallel", &parallel_count), NC_NOERR);
  ASSERT_EQ(parallel_count, 2u);
  std::array<double, 2> parallels_deg = {};
  ASSERT_EQ(nc_get_att_double(ncid, variable, "standard_parallel", parallels_deg.data()), NC_NOERR);
  EXPECT_EQ(parallels_deg[0], 49.0);
  EXPECT_EQ(parallels_deg[1], 44.0);
  int epsg = 0;
  ASSERT_EQ(nc_get_att_int(ncid, variable, "epsg", &epsg), NC_NOERR);
  EXPECT_EQ(epsg, 2154);
  EXPECT_EQ(netcdf.text_attribute("crs", "EPSG_code"), "EPSG:2154");
  EXPECT_EQ(netcdf.text_attribute("crs", "grid_mapping_name"), "lambert_conformal_conic");
  EXPECT_EQ(netcdf.text_attribute("crs", "projected_crs_name"), "RGF93 v1 / Lambert-93");

  // Lambert-93's area of use reads "France metropolitaine" with an accent; the attribute must be ASCII.
  const std::string wkt = netcdf.text_attribute("crs", "crs_wkt");
  EXPECT_NE(crs.wkt.find("m\xC3\xA9tropolitaine"), std::string::npos) << "PROJ's WKT changed; pick another accent";
  EXPECT_NE(wkt.find("m?tropolitaine"), std::string::npos) << wkt;
  EXPECT_TRUE(std::all_of(wkt.begin(), wkt.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; }));
  EXPECT_EQ(netcdf.text_attribute("crs", "spatial_ref"), wkt);
  EXPECT_EQ(netcdf.close(), NC_NOERR);
}

}  // namespace
