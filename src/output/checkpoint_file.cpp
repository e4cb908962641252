#include "output/checkpoint_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <netcdf.h>
#include <unistd.h>

#include <array>
#include <system_error>

namespace swesph {

namespace {

// Marks a file as a checkpoint of this layout; a reader refuses any other.
constexpr const char* kFormatAttribute = "swesph_checkpoint_format";
constexpr const char* kFormat = "swesph checkpoint 1";
constexpr const char* kTextPrefix = "text:";  // global attributes holding text entries

}  // namespace

namespace {

// On the disk, not only in the page cache: after a power cut the renamed checkpoint is whole or the old one is there.
void flush_to_disk(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void CheckpointWriter::write(const std::filesystem::path& path) const {
  std::filesystem::path partial = path;
  partial += ".partial";
  try {
    NetcdfFile file = NetcdfFile::create(partial, NetcdfFile::CreateMode::Overwrite);
    file.put_attribute(global_attributes, kFormatAttribute, kFormat);
    std::vector<std::pair<VariableId, const std::vector<double>*>> arrays;
    std::vector<std::pair<VariableId, double>> numbers;
    std::vector<std::pair<VariableId, long long>> integers;
    for (const auto& [name, entry] : entries_) {
      if (const auto* values = std::get_if<std::vector<double>>(&entry)) {
        const DimensionId dimension = file.define_dimension(name + ".length", NetcdfFile::unlimited);
        arrays.emplace_back(file.define_variable(name, NC_DOUBLE, std::array{dimension}), values);
      } else if (const auto* number = std::get_if<double>(&entry)) {
        numbers.emplace_back(file.define_variable(name, NC_DOUBLE, {}), *number);
      } else if (const auto* integer = std::get_if<long long>(&entry)) {
        integers.emplace_back(file.define_variable(name, NC_INT64, {}), *integer);
      } else {
        file.put_attribute(global_attributes, kTextPrefix + name, ascii_only(std::get<Text>(entry).value));
      }
    }
    file.end_definitions();
    for (const auto& [variable, values] : arrays) {
      if (values->empty()) continue;
      const std::array<std::size_t, 1> start{0}, count{values->size()};
      file.put_slice(variable, start, count, *values);
    }
    for (const auto& [variable, number] : numbers) file.put_values(variable, std::span(&number, 1));
    for (const auto& [variable, integer] : integers) file.put_values(variable, std::span(&integer, 1));
    file.close();
  } catch (const OutputError&) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);  // the previous checkpoint stays as it was
    throw;
  }
  flush_to_disk(partial);
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error)
    throw OutputError(fmt::format("checkpoint '{}': cannot rename '{}' onto it: {}", path.string(), partial.string(),
                                  error.message()));
  flush_to_disk(path.has_parent_path() ? path.parent_path() : std::filesystem::path("."));
}

CheckpointReader::CheckpointReader(const std::filesystem::path& path) : path_(path) {
  int ncid = -1;
  if (const int status = nc_open(path.c_str(), NC_NOWRITE, &ncid); status != NC_NOERR)
    throw CheckpointError(fmt::format("checkpoint '{}': cannot open it: {}", path.string(), nc_strerror(status)));
  const auto fail = [&](const std::string& what) {
    nc_close(ncid);
    throw CheckpointError(fmt::format("checkpoint '{}': {}", path.string(), what));
  };
  const auto text_attribute = [&](const char* name, std::string& out) {
    std::size_t length = 0;
    nc_type type = NC_NAT;
    if (nc_inq_att(ncid, NC_GLOBAL, name, &type, &length) != NC_NOERR || type != NC_CHAR) return false;
    out.assign(length, '\0');
    return nc_get_att_text(ncid, NC_GLOBAL, name, out.data()) == NC_NOERR;
  };
  std::string format;
  if (!text_attribute(kFormatAttribute, format) || format != kFormat)
    fail(
        fmt::format("not a swesph checkpoint (no global attribute {} = \"{}\"); checkpoints are the "
                    "<output>_checkpoint.nc files a run writes",
                    kFormatAttribute, kFormat));
  int variables = 0, attributes = 0;
  nc_inq_nvars(ncid, &variables);
  nc_inq_natts(ncid, &attributes);
  for (int a = 0; a < attributes; ++a) {
    char name[NC_MAX_NAME + 1] = {};
    nc_inq_attname(ncid, NC_GLOBAL, a, name);
    const std::string attribute = name;
    if (attribute.rfind(kTextPrefix, 0) != 0) continue;
    std::string value;
    if (!text_attribute(name, value)) fail("cannot read attribute " + attribute);
    texts_[attribute.substr(std::string(kTextPrefix).size())] = value;
  }
  for (int v = 0; v < variables; ++v) {
    char name[NC_MAX_NAME + 1] = {};
    nc_type type = NC_NAT;
    int dimensions = 0;
    nc_inq_var(ncid, v, name, &type, &dimensions, nullptr, nullptr);
    if (dimensions == 0 && type == NC_DOUBLE) {
      double value = 0.0;
      if (nc_get_var_double(ncid, v, &value) != NC_NOERR) fail(fmt::format("cannot read {}", name));
      numbers_[name] = value;
    } else if (dimensions == 0 && type == NC_INT64) {
      long long value = 0;
      if (nc_get_var_longlong(ncid, v, &value) != NC_NOERR) fail(fmt::format("cannot read {}", name));
      integers_[name] = value;
    } else if (dimensions == 1 && type == NC_DOUBLE) {
      int dimension = 0;
      std::size_t length = 0;
      nc_inq_vardimid(ncid, v, &dimension);
      nc_inq_dimlen(ncid, dimension, &length);
      std::vector<double>& values = arrays_[name];
      values.resize(length);
      if (length > 0 && nc_get_var_double(ncid, v, values.data()) != NC_NOERR)
        fail(fmt::format("cannot read {}", name));
    } else {
      fail(fmt::format("variable {} is of no kind a checkpoint holds", name));
    }
  }
  nc_close(ncid);
}

void CheckpointReader::missing(const std::string& name, const char* kind) const {
  throw CheckpointError(
      fmt::format("checkpoint '{}' has no {} '{}': it was written by another version of swesph or "
                  "for another case",
                  path_.string(), kind, name));
}

double CheckpointReader::number(const std::string& name) const {
  const auto it = numbers_.find(name);
  if (it == numbers_.end()) missing(name, "number");
  return it->second;
}

long long CheckpointReader::integer(const std::string& name) const {
  const auto it = integers_.find(name);
  if (it == integers_.end()) missing(name, "integer");
  return it->second;
}

const std::vector<double>& CheckpointReader::array(const std::string& name) const {
  const auto it = arrays_.find(name);
  if (it == arrays_.end()) missing(name, "array");
  return it->second;
}

const std::string& CheckpointReader::text(const std::string& name) const {
  const auto it = texts_.find(name);
  if (it == texts_.end()) missing(name, "text");
  return it->second;
}

bool CheckpointReader::has(const std::string& name) const {
  return numbers_.count(name) != 0 || integers_.count(name) != 0 || arrays_.count(name) != 0 || texts_.count(name) != 0;
}

std::vector<std::string> CheckpointReader::arrays_under(const std::string& prefix) const {
  std::vector<std::string> names;
  for (const auto& [name, values] : arrays_)
    if (name.rfind(prefix, 0) == 0) names.push_back(name.substr(prefix.size()));
  return names;
}

}  // namespace swesph
