// Where the channel is on the Earth. A case may give its centreline as a polyline of x/y vertices (m) in a
// projected coordinate reference system (an EPSG code); chainage is the distance along that polyline from its
// first vertex. From it the output files get node x/y, lon/lat (PROJ), and a CF grid-mapping variable `crs`
// (CF 1.8 section 5.6 and appendix F, with crs_wkt) that GDAL/OGR and QGIS read.
// Without a centreline the channel is a local straight line (x = chainage, y = 0) and no CRS is written.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "output/netcdf_file.hpp"

namespace swesph {

// A CRS PROJ does not know, one that is not projected, or one CF has no grid mapping for.
class GeoreferenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A CRS as the output files describe it.
struct CoordinateReferenceSystem {
  std::string identifier;  // as given, e.g. "EPSG:32633"
  int epsg_code = 0;
  std::string name;  // e.g. "WGS 84 / UTM zone 33N"
  std::string wkt;   // WKT2:2019, for crs_wkt (CF) and spatial_ref (GDAL)
  // CF grid-mapping attributes (grid_mapping_name, the projection's parameters, the ellipsoid, datum and prime
  // meridian), each list in the order it is written. Angles are in degrees, lengths in metres (CF's units).
  // A number attribute holds a list because some have two values: standard_parallel of a secant conic.
  std::vector<std::pair<std::string, std::string>> text_attributes;
  std::vector<std::pair<std::string, std::vector<double>>> number_attributes;
};

// Looks the CRS up in PROJ's database. The identifier is "EPSG:<code>" (any case). The CRS must be projected with
// metre axes (chainage is a length along the centreline) and use a projection method CF names: Transverse
// Mercator, Lambert Conic Conformal (1SP, 2SP), Lambert Azimuthal Equal Area, Albers Equal Area, Mercator (variants
// A, B) or Polar Stereographic (variants A, B). Throws GeoreferenceError naming the identifier and the reason.
CoordinateReferenceSystem describe_crs(const std::string& identifier);

// Projected x/y (m) in a CRS to longitude/latitude (degrees, WGS 84 axis order lon, lat) through PROJ. x is the
// easting and y the northing whatever axis order the CRS's definition has (GIS order). Through the best datum
// transformation PROJ has for the point (e.g. a Helmert fit without grids: metre level, not centimetre).
// lon_lat may be called from several threads: the PROJ handles are used under a lock.
class GeographicTransform {
 public:
  // Throws GeoreferenceError if the identifier is not an EPSG code of a projected CRS with metre axes.
  explicit GeographicTransform(const std::string& crs_identifier);
  ~GeographicTransform();
  GeographicTransform(const GeographicTransform&) = delete;
  GeographicTransform& operator=(const GeographicTransform&) = delete;
  // Throws GeoreferenceError if PROJ cannot transform the point (e.g. far outside the projection's domain).
  std::pair<double, double> lon_lat(double x_m, double y_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A polyline centreline. Chainage 0 is the first vertex; beyond either end, points continue along the end
// segment (an output node may sit a rounding error past the last vertex).
class Centreline {
 public:
  // At least two vertices, no two consecutive ones equal, all finite; throws std::invalid_argument otherwise.
  Centreline(std::vector<double> x_m, std::vector<double> y_m);
  double length_m() const { return cumulative_m_.back(); }
  // x/y (m) at a chainage, by linear interpolation between vertices; throws std::invalid_argument if not finite.
  std::pair<double, double> point_at(double chainage_m) const;
  const std::vector<double>& x_m() const { return x_m_; }
  const std::vector<double>& y_m() const { return y_m_; }

 private:
  std::vector<double> x_m_, y_m_, cumulative_m_;
};

// Defines the scalar int variable `crs` carrying the CRS's attributes (define mode); returns it. Besides the CF
// attributes: crs_wkt and GDAL's spatial_ref (both the WKT), epsg (int) and EPSG_code ("EPSG:32633"). Text is
// written through ascii_only (a WKT's area-of-use text may have accents).
VariableId define_crs_variable(NetcdfFile& file, const CoordinateReferenceSystem& crs);

// Points along the channel placed on the Earth: what a writer needs for node or station coordinates.
struct PlacedPoints {
  std::vector<double> x_m, y_m;          // projected (or local: x = chainage, y = 0)
  std::vector<double> lon_deg, lat_deg;  // empty without a CRS
};

}  // namespace swesph
