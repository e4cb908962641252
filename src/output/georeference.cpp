// Georeferencing through PROJ's C API: a CRS's CF grid-mapping description (describe_crs), projected x/y to
// WGS 84 longitude/latitude (GeographicTransform), chainage along a polyline centreline (Centreline) and the
// netCDF `crs` variable (define_crs_variable).
#include "output/georeference.hpp"

#include <fmt/format.h>
#include <netcdf.h>
#include <proj.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <numbers>
#include <span>
#include <string_view>

namespace swesph {

namespace {

struct ContextDeleter {
  void operator()(PJ_CONTEXT* context) const { proj_context_destroy(context); }
};
struct ObjectDeleter {
  void operator()(PJ* object) const { proj_destroy(object); }
};
using ObjectPtr = std::unique_ptr<PJ, ObjectDeleter>;

// A PROJ context of our own (PROJ contexts must not be shared between threads). It collects PROJ's log messages
// so that they go into our exceptions instead of onto stderr. Not movable: PROJ holds the messages' address.
class ProjContext {
 public:
  ProjContext() : context_(proj_context_create()) {
    if (!context_) throw GeoreferenceError("PROJ could not create a context (out of memory?)");
    proj_log_func(context_.get(), &messages_, &collect_message);
  }
  ProjContext(const ProjContext&) = delete;
  ProjContext& operator=(const ProjContext&) = delete;

  PJ_CONTEXT* get() const { return context_.get(); }

  // What PROJ said about the last failure: its log messages if any, else its error code's text.
  std::string failure_reason() const {
    std::string reason;
    for (const std::string& message : messages_) {
      if (!reason.empty()) reason += "; ";
      reason += message;
    }
    const int error_code = proj_context_errno(context_.get());
    if (reason.empty() && error_code != 0) reason = proj_context_errno_string(context_.get(), error_code);
    return reason.empty() ? "no reason given by PROJ" : reason;
  }
  void forget_messages() { messages_.clear(); }

 private:
  static void collect_message(void* messages, int /*level*/, const char* message) {
    static_cast<std::vector<std::string>*>(messages)->emplace_back(message != nullptr ? message : "");
  }

  std::unique_ptr<PJ_CONTEXT, ContextDeleter> context_;
  std::vector<std::string> messages_;
};

// "EPSG:32633" or "epsg:32633" -> 32633.
int parse_epsg_code(const std::string& identifier) {
  constexpr std::string_view prefix = "EPSG:";
  const auto invalid = [&] {
    return GeoreferenceError(
        fmt::format("CRS identifier '{}' is not of the form EPSG:<code> (e.g. EPSG:32633 for UTM zone 33N)",
                    ascii_only(identifier)));
  };
  if (identifier.size() <= prefix.size() || identifier.size() > prefix.size() + 9) throw invalid();
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (std::toupper(static_cast<unsigned char>(identifier[i])) != prefix[i]) throw invalid();
  }
  int code = 0;
  for (std::size_t i = prefix.size(); i < identifier.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(identifier[i]))) throw invalid();
    code = code * 10 + (identifier[i] - '0');
  }
  return code;
}

std::string type_description(PJ_TYPE type) {
  switch (type) {
    case PJ_TYPE_GEOGRAPHIC_2D_CRS:
    case PJ_TYPE_GEOGRAPHIC_3D_CRS:
    case PJ_TYPE_GEOGRAPHIC_CRS:
      return "a geographic CRS (degrees)";
    case PJ_TYPE_GEOCENTRIC_CRS:
      return "a geocentric CRS";
    case PJ_TYPE_VERTICAL_CRS:
      return "a vertical CRS";
    case PJ_TYPE_COMPOUND_CRS:
      return "a compound CRS (give its horizontal, projected part)";
    case PJ_TYPE_ENGINEERING_CRS:
      return "an engineering CRS";
    default:
      return "not a projected CRS";
  }
}

// The EPSG CRS, checked to be projected with metre axes: the centreline's x/y and chainage are in metres.
ObjectPtr create_projected_crs(ProjContext& context, const std::string& identifier) {
  const std::string code = std::to_string(parse_epsg_code(identifier));
  context.forget_messages();
  ObjectPtr crs(proj_create_from_database(context.get(), "EPSG", code.c_str(), PJ_CATEGORY_CRS, 0, nullptr));
  if (!crs) {
    throw GeoreferenceError(
        fmt::format("CRS '{}' is not in PROJ's database: {}", ascii_only(identifier), context.failure_reason()));
  }
  const PJ_TYPE type = proj_get_type(crs.get());
  if (type != PJ_TYPE_PROJECTED_CRS) {
    throw GeoreferenceError(fmt::format(
        "CRS '{}' ({}) is {}; chainage needs metres, so a projected CRS is required, e.g. a UTM zone such as "
        "EPSG:32633",
        ascii_only(identifier), ascii_only(proj_get_name(crs.get())), type_description(type)));
  }
  const ObjectPtr coordinate_system(proj_crs_get_coordinate_system(context.get(), crs.get()));
  const int axis_count = coordinate_system ? proj_cs_get_axis_count(context.get(), coordinate_system.get()) : 0;
  if (axis_count < 2) {
    throw GeoreferenceError(fmt::format("CRS '{}': PROJ gives no two-axis coordinate system: {}",
                                        ascii_only(identifier), context.failure_reason()));
  }
  for (int axis = 0; axis < axis_count; ++axis) {
    double metres_per_unit = 0.0;
    const char* unit_name = nullptr;
    proj_cs_get_axis_info(context.get(), coordinate_system.get(), axis, nullptr, nullptr, nullptr, &metres_per_unit,
                          &unit_name, nullptr, nullptr);
    if (metres_per_unit != 1.0) {
      throw GeoreferenceError(fmt::format(
          "CRS '{}' ({}) has its coordinates in {}; chainage and the centreline are in metres, so a CRS with "
          "metre axes is required",
          ascii_only(identifier), ascii_only(proj_get_name(crs.get())), unit_name != nullptr ? unit_name : "?"));
    }
  }
  return crs;
}

double to_degrees(double value, double radians_per_unit, const char* unit_name) {
  const std::string_view unit = unit_name != nullptr ? unit_name : "";
  if (unit == "degree") return value;
  // 400 grad = 360 degrees. Not through PROJ's factor, which is rounded to 15 digits, nor times 0.9, which is not
  // a binary fraction: the product with 360 is exact for the usual values, so 52 grad becomes exactly 46.8.
  if (unit == "grad") return value * 360.0 / 400.0;
  return value * radians_per_unit * (180.0 / std::numbers::pi);
}

// One CF attribute fed by one EPSG parameter of the conversion. Several entries may share a CF name
// (standard_parallel collects both of a secant conic), and one EPSG parameter may feed two CF names.
struct ParameterMapping {
  int epsg_parameter_code;
  const char* cf_name;
};
struct MethodMapping {
  int epsg_method_code;
  const char* grid_mapping_name;
  std::vector<ParameterMapping> parameters;
};

// EPSG parameter codes (EPSG dataset, "coordinate operation parameter").
constexpr int latitude_of_natural_origin = 8801;
constexpr int longitude_of_natural_origin = 8802;
constexpr int scale_factor_at_natural_origin = 8805;
constexpr int false_easting = 8806;
constexpr int false_northing = 8807;
constexpr int latitude_of_false_origin = 8821;
constexpr int longitude_of_false_origin = 8822;
constexpr int latitude_of_first_standard_parallel = 8823;
constexpr int latitude_of_second_standard_parallel = 8824;
constexpr int easting_at_false_origin = 8826;
constexpr int northing_at_false_origin = 8827;
constexpr int latitude_of_standard_parallel = 8832;
constexpr int longitude_of_origin = 8833;

constexpr int polar_stereographic_variant_b = 9829;

// CF 1.8 appendix F's grid mappings for the EPSG methods (EPSG method codes).
const std::vector<MethodMapping>& supported_methods() {
  static const std::vector<MethodMapping> methods = {
      {9807,
       "transverse_mercator",
       {{latitude_of_natural_origin, "latitude_of_projection_origin"},
        {longitude_of_natural_origin, "longitude_of_central_meridian"},
        {false_easting, "false_easting"},
        {false_northing, "false_northing"},
        {scale_factor_at_natural_origin, "scale_factor_at_central_meridian"}}},
      {9802,
       "lambert_conformal_conic",
       {{latitude_of_first_standard_parallel, "standard_parallel"},
        {latitude_of_second_standard_parallel, "standard_parallel"},
        {longitude_of_false_origin, "longitude_of_central_meridian"},
        {latitude_of_false_origin, "latitude_of_projection_origin"},
        {easting_at_false_origin, "false_easting"},
        {northing_at_false_origin, "false_northing"}}},
      // CF's lambert_conformal_conic has no scale factor; GDAL reads scale_factor_at_projection_origin for 1SP.
      {9801,
       "lambert_conformal_conic",
       {{latitude_of_natural_origin, "standard_parallel"},
        {longitude_of_natural_origin, "longitude_of_central_meridian"},
        {latitude_of_natural_origin, "latitude_of_projection_origin"},
        {false_easting, "false_easting"},
        {false_northing, "false_northing"},
        {scale_factor_at_natural_origin, "scale_factor_at_projection_origin"}}},
      {9820,
       "lambert_azimuthal_equal_area",
       {{longitude_of_natural_origin, "longitude_of_projection_origin"},
        {latitude_of_natural_origin, "latitude_of_projection_origin"},
        {false_easting, "false_easting"},
        {false_northing, "false_northing"}}},
      {9822,
       "albers_conical_equal_area",
       {{latitude_of_first_standard_parallel, "standard_parallel"},
        {latitude_of_second_standard_parallel, "standard_parallel"},
        {longitude_of_false_origin, "longitude_of_central_meridian"},
        {latitude_of_false_origin, "latitude_of_projection_origin"},
        {easting_at_false_origin, "false_easting"},
        {northing_at_false_origin, "false_northing"}}},
      {9804,
       "mercator",
       {{longitude_of_natural_origin, "longitude_of_projection_origin"},
        {scale_factor_at_natural_origin, "scale_factor_at_projection_origin"},
        {false_easting, "false_easting"},
        {false_northing, "false_northing"}}},
      {9805,
       "mercator",
       {{longitude_of_natural_origin, "longitude_of_projection_origin"},
        {latitude_of_first_standard_parallel, "standard_parallel"},
        {false_easting, "false_easting"},
        {false_northing, "false_northing"}}},
      {9810,
       "polar_stereographic",
       {{longitude_of_natural_origin, "straight_vertical_longitude_from_pole"},
        {latitude_of_natural_origin, "latitude_of_projection_origin"},
        {scale_factor_at_natural_origin, "scale_factor_at_projection_origin"},
        {false_easting, "false_easting"},
        {false_northing, "false_northing"}}},
      // latitude_of_projection_origin (+-90) follows from the standard parallel's hemisphere; added below.
      {polar_stereographic_variant_b,
       "polar_stereographic",
       {{longitude_of_origin, "straight_vertical_longitude_from_pole"},
        {latitude_of_standard_parallel, "standard_parallel"},
        {false_easting, "false_easting"},
        {false_northing, "false_northing"}}},
  };
  return methods;
}

std::string supported_method_list() {
  return "Transverse Mercator (EPSG method 9807), Lambert Conic Conformal 2SP (9802) and 1SP (9801), Lambert "
         "Azimuthal Equal Area (9820), Albers Equal Area (9822), Mercator variant A (9804) and B (9805), Polar "
         "Stereographic variant A (9810) and B (9829)";
}

// A conversion parameter in CF's units: angles in degrees, lengths in metres, scales as a plain ratio.
struct ConversionParameter {
  int epsg_code = 0;
  double value = 0.0;
};

std::vector<ConversionParameter> conversion_parameters(ProjContext& context, const PJ* conversion,
                                                       const std::string& identifier) {
  std::vector<ConversionParameter> parameters;
  const int count = proj_coordoperation_get_param_count(context.get(), conversion);
  for (int index = 0; index < count; ++index) {
    const char* name = nullptr;
    const char* authority = nullptr;
    const char* code = nullptr;
    double value = 0.0;
    double unit_factor = 0.0;  // radians, metres or unity per unit of value
    const char* unit_name = nullptr;
    const char* unit_category = nullptr;
    if (!proj_coordoperation_get_param(context.get(), conversion, index, &name, &authority, &code, &value, nullptr,
                                       &unit_factor, &unit_name, nullptr, nullptr, &unit_category)) {
      throw GeoreferenceError(fmt::format("CRS '{}': PROJ could not give conversion parameter {}: {}",
                                          ascii_only(identifier), index, context.failure_reason()));
    }
    if (authority == nullptr || std::strcmp(authority, "EPSG") != 0 || code == nullptr) continue;
    const std::string_view category = unit_category != nullptr ? unit_category : "";
    double cf_value = value;
    if (category == "angular") {
      cf_value = to_degrees(value, unit_factor, unit_name);
    } else if (category == "linear" || category == "scale") {
      cf_value = value * unit_factor;  // to metres, or to a ratio (e.g. from parts per million)
    }
    parameters.push_back({std::atoi(code), cf_value});
  }
  return parameters;
}

void append_number(std::vector<std::pair<std::string, std::vector<double>>>& attributes, const std::string& name,
                   double value) {
  const auto existing = std::find_if(attributes.begin(), attributes.end(),
                                     [&](const auto& attribute) { return attribute.first == name; });
  if (existing != attributes.end()) {
    existing->second.push_back(value);
  } else {
    attributes.emplace_back(name, std::vector<double>{value});
  }
}

void add_projection_attributes(ProjContext& context, const PJ* crs, const std::string& identifier,
                               CoordinateReferenceSystem& description) {
  const ObjectPtr conversion(proj_crs_get_coordoperation(context.get(), crs));
  if (!conversion) {
    throw GeoreferenceError(
        fmt::format("CRS '{}': PROJ gives no map projection: {}", ascii_only(identifier), context.failure_reason()));
  }
  const char* method_name = nullptr;
  const char* method_authority = nullptr;
  const char* method_code = nullptr;
  proj_coordoperation_get_method_info(context.get(), conversion.get(), &method_name, &method_authority, &method_code);
  const int epsg_method =
      method_authority != nullptr && std::strcmp(method_authority, "EPSG") == 0 && method_code != nullptr
          ? std::atoi(method_code)
          : 0;
  const auto& methods = supported_methods();
  const auto method = std::find_if(methods.begin(), methods.end(), [&](const MethodMapping& mapping) {
    return mapping.epsg_method_code == epsg_method;
  });
  if (method == methods.end()) {
    throw GeoreferenceError(fmt::format(
        "CRS '{}' ({}) uses the projection method '{}' ({}:{}), for which CF has no grid mapping here; supported "
        "are {}",
        ascii_only(identifier), ascii_only(description.name), method_name != nullptr ? method_name : "?",
        method_authority != nullptr ? method_authority : "?", method_code != nullptr ? method_code : "?",
        supported_method_list()));
  }

  description.text_attributes.emplace_back("grid_mapping_name", method->grid_mapping_name);
  const std::vector<ConversionParameter> parameters = conversion_parameters(context, conversion.get(), identifier);
  const auto parameter_value = [&](int epsg_parameter_code) {
    const auto found = std::find_if(parameters.begin(), parameters.end(), [&](const ConversionParameter& parameter) {
      return parameter.epsg_code == epsg_parameter_code;
    });
    if (found == parameters.end()) {
      throw GeoreferenceError(fmt::format("CRS '{}': its '{}' conversion lacks EPSG parameter {}",
                                          ascii_only(identifier), method_name, epsg_parameter_code));
    }
    return found->value;
  };
  for (const ParameterMapping& mapping : method->parameters) {
    append_number(description.number_attributes, mapping.cf_name, parameter_value(mapping.epsg_parameter_code));
  }
  if (epsg_method == polar_stereographic_variant_b) {
    const double pole_deg = parameter_value(latitude_of_standard_parallel) < 0.0 ? -90.0 : 90.0;
    append_number(description.number_attributes, "latitude_of_projection_origin", pole_deg);
  }
}

// The ellipsoid, prime meridian and datum attributes, in the order GDAL writes them.
void add_geodetic_attributes(ProjContext& context, const PJ* crs, const std::string& identifier,
                             CoordinateReferenceSystem& description) {
  const auto fail = [&](std::string_view what) {
    return GeoreferenceError(
        fmt::format("CRS '{}': PROJ gives no {}: {}", ascii_only(identifier), what, context.failure_reason()));
  };
  const ObjectPtr ellipsoid(proj_get_ellipsoid(context.get(), crs));
  double semi_major_m = 0.0;
  double semi_minor_m = 0.0;
  int semi_minor_computed = 0;
  double inverse_flattening = 0.0;
  if (!ellipsoid || !proj_ellipsoid_get_parameters(context.get(), ellipsoid.get(), &semi_major_m, &semi_minor_m,
                                                   &semi_minor_computed, &inverse_flattening)) {
    throw fail("ellipsoid");
  }
  if (inverse_flattening == 0.0) {  // a sphere: CF gives it as earth_radius
    description.number_attributes.emplace_back("earth_radius", std::vector<double>{semi_major_m});
  } else {
    description.number_attributes.emplace_back("semi_major_axis", std::vector<double>{semi_major_m});
    description.number_attributes.emplace_back("semi_minor_axis", std::vector<double>{semi_minor_m});
    description.number_attributes.emplace_back("inverse_flattening", std::vector<double>{inverse_flattening});
  }
  description.text_attributes.emplace_back("reference_ellipsoid_name", proj_get_name(ellipsoid.get()));

  const ObjectPtr prime_meridian(proj_get_prime_meridian(context.get(), crs));
  double longitude = 0.0;
  double radians_per_unit = 0.0;
  const char* unit_name = nullptr;
  if (!prime_meridian || !proj_prime_meridian_get_parameters(context.get(), prime_meridian.get(), &longitude,
                                                             &radians_per_unit, &unit_name)) {
    throw fail("prime meridian");
  }
  description.number_attributes.emplace_back("longitude_of_prime_meridian",
                                             std::vector<double>{to_degrees(longitude, radians_per_unit, unit_name)});
  description.text_attributes.emplace_back("prime_meridian_name", proj_get_name(prime_meridian.get()));

  const ObjectPtr geodetic_crs(proj_crs_get_geodetic_crs(context.get(), crs));
  if (!geodetic_crs) throw fail("geographic CRS");
  description.text_attributes.emplace_back("geographic_crs_name", proj_get_name(geodetic_crs.get()));

  // Recent EPSG CRSs (WGS 84, ETRS89) have a datum ensemble instead of a single datum.
  ObjectPtr datum(proj_crs_get_datum(context.get(), crs));
  if (!datum) datum.reset(proj_crs_get_datum_ensemble(context.get(), crs));
  if (!datum) throw fail("datum or datum ensemble");
  description.text_attributes.emplace_back("horizontal_datum_name", proj_get_name(datum.get()));
  description.text_attributes.emplace_back("projected_crs_name", description.name);
}

}  // namespace

CoordinateReferenceSystem describe_crs(const std::string& identifier) {
  ProjContext context;
  const ObjectPtr crs = create_projected_crs(context, identifier);

  CoordinateReferenceSystem description;
  description.identifier = identifier;
  description.epsg_code = parse_epsg_code(identifier);
  description.name = proj_get_name(crs.get());
  const std::array<const char*, 2> wkt_options = {"MULTILINE=NO", nullptr};
  const char* wkt = proj_as_wkt(context.get(), crs.get(), PJ_WKT2_2019, wkt_options.data());
  if (wkt == nullptr) {
    throw GeoreferenceError(
        fmt::format("CRS '{}': PROJ could not write it as WKT: {}", ascii_only(identifier), context.failure_reason()));
  }
  description.wkt = wkt;
  add_geodetic_attributes(context, crs.get(), identifier, description);
  add_projection_attributes(context, crs.get(), identifier, description);
  return description;
}

struct GeographicTransform::Impl {
  std::string crs_identifier;
  ProjContext context;  // declared before the transform, so destroyed after it
  ObjectPtr transform;
  std::mutex mutex;  // a PJ is not safe to use from two threads at once
};

GeographicTransform::GeographicTransform(const std::string& crs_identifier) : impl_(std::make_unique<Impl>()) {
  impl_->crs_identifier = crs_identifier;
  ProjContext& context = impl_->context;
  const ObjectPtr crs = create_projected_crs(context, crs_identifier);
  const ObjectPtr wgs84(proj_create_from_database(context.get(), "EPSG", "4326", PJ_CATEGORY_CRS, 0, nullptr));
  if (!wgs84) {
    throw GeoreferenceError(fmt::format("PROJ's database lacks WGS 84 (EPSG:4326): {}", context.failure_reason()));
  }
  const ObjectPtr transform(proj_create_crs_to_crs_from_pj(context.get(), crs.get(), wgs84.get(), nullptr, nullptr));
  if (!transform) {
    throw GeoreferenceError(fmt::format("PROJ found no transformation from '{}' to WGS 84: {}",
                                        ascii_only(crs_identifier), context.failure_reason()));
  }
  // EPSG:4326 is latitude first; GIS order (lon, lat) is what the output files want.
  impl_->transform.reset(proj_normalize_for_visualization(context.get(), transform.get()));
  if (!impl_->transform) {
    throw GeoreferenceError(fmt::format("PROJ could not put '{}' to WGS 84 in longitude, latitude order: {}",
                                        ascii_only(crs_identifier), context.failure_reason()));
  }
}

GeographicTransform::~GeographicTransform() = default;

std::pair<double, double> GeographicTransform::lon_lat(double x_m, double y_m) const {
  const std::lock_guard lock(impl_->mutex);
  PJ* transform = impl_->transform.get();
  impl_->context.forget_messages();
  proj_errno_reset(transform);
  const PJ_COORD lon_lat = proj_trans(transform, PJ_FWD, proj_coord(x_m, y_m, 0.0, 0.0));
  const int error_code = proj_errno(transform);
  if (error_code != 0 || !std::isfinite(lon_lat.xy.x) || !std::isfinite(lon_lat.xy.y)) {
    const std::string reason = error_code != 0
                                   ? std::string(proj_context_errno_string(impl_->context.get(), error_code))
                                   : impl_->context.failure_reason();
    throw GeoreferenceError(fmt::format("PROJ could not transform x = {} m, y = {} m in '{}' to longitude/latitude: {}",
                                        x_m, y_m, ascii_only(impl_->crs_identifier), reason));
  }
  return {lon_lat.xy.x, lon_lat.xy.y};
}

Centreline::Centreline(std::vector<double> x_m, std::vector<double> y_m) : x_m_(std::move(x_m)), y_m_(std::move(y_m)) {
  if (x_m_.size() != y_m_.size()) {
    throw std::invalid_argument(
        fmt::format("centreline: {} x values but {} y values; each vertex needs both", x_m_.size(), y_m_.size()));
  }
  if (x_m_.size() < 2) {
    throw std::invalid_argument(fmt::format("centreline: needs at least 2 vertices, has {}", x_m_.size()));
  }
  const std::size_t count = x_m_.size();
  cumulative_m_.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    // Vertices are numbered from 1 in messages, as a user counts them in the case file.
    if (!std::isfinite(x_m_[i]) || !std::isfinite(y_m_[i])) {
      throw std::invalid_argument(
          fmt::format("centreline vertex {} of {} is not finite: x = {} m, y = {} m", i + 1, count, x_m_[i], y_m_[i]));
    }
    if (i == 0) {
      cumulative_m_.push_back(0.0);
      continue;
    }
    const double segment_m = std::hypot(x_m_[i] - x_m_[i - 1], y_m_[i] - y_m_[i - 1]);
    if (segment_m == 0.0) {
      throw std::invalid_argument(
          fmt::format("centreline vertex {} of {} repeats vertex {} at x = {} m, y = {} m; consecutive vertices must "
                      "differ",
                      i + 1, count, i, x_m_[i], y_m_[i]));
    }
    cumulative_m_.push_back(cumulative_m_.back() + segment_m);
  }
}

std::pair<double, double> Centreline::point_at(double chainage_m) const {
  if (!std::isfinite(chainage_m)) {
    throw std::invalid_argument(fmt::format("centreline: chainage {} m is not finite", chainage_m));
  }
  // The segment whose chainage span holds the point; the first and last segments also take the chainages beyond
  // the ends, which extrapolates along them.
  const auto after = std::upper_bound(cumulative_m_.begin() + 1, cumulative_m_.end() - 1, chainage_m);
  const auto segment = static_cast<std::size_t>(after - cumulative_m_.begin()) - 1;
  const double fraction = (chainage_m - cumulative_m_[segment]) / (cumulative_m_[segment + 1] - cumulative_m_[segment]);
  // std::lerp is exact at both vertices, so a node on a vertex lands on it.
  return {std::lerp(x_m_[segment], x_m_[segment + 1], fraction), std::lerp(y_m_[segment], y_m_[segment + 1], fraction)};
}

VariableId define_crs_variable(NetcdfFile& file, const CoordinateReferenceSystem& crs) {
  const VariableId variable = file.define_variable("crs", NC_INT, {});
  const std::string wkt = ascii_only(crs.wkt);
  file.put_attribute(variable, "crs_wkt", wkt);
  for (const auto& [name, text] : crs.text_attributes) file.put_attribute(variable, name, ascii_only(text));
  for (const auto& [name, values] : crs.number_attributes) {
    file.put_attribute(variable, name, std::span<const double>(values));
  }
  file.put_attribute(variable, "spatial_ref", wkt);  // GDAL's older name for the same WKT
  if (crs.epsg_code > 0) {
    const std::array<int, 1> epsg = {crs.epsg_code};
    file.put_attribute(variable, "epsg", std::span<const int>(epsg));
    file.put_attribute(variable, "EPSG_code", fmt::format("EPSG:{}", crs.epsg_code));
  }
  return variable;
}

}  // namespace swesph
