#include "meniscus/morphology/sidecar.hpp"

#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "meniscus/common/atomic_file.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/common/printable.hpp"

namespace meniscus::morphology {

namespace {

using Json = nlohmann::json;

// Reads one sidecar's fields and names the file and the field in every refusal.
class SidecarFields {
 public:
  explicit SidecarFields(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void refuse(const std::string& field, const std::string& message) const {
    throw InputError(printable(source_), field + ": " + message);
  }
  const Json& required(const Json& object, const std::string& key, const std::string& path) const {
    const auto it = object.find(key);
    if (it == object.end()) refuse(path, "missing (expected " + expected_of(path) + ")");
    return *it;
  }
  double number(const Json& value, const std::string& path) const {
    if (!value.is_number()) refuse(path, "expected a number, got " + printable(value.dump()));
    return value.get<double>();
  }
  double positive(const Json& value, const std::string& path) const {
    const double v = number(value, path);
    if (!(v > 0)) refuse(path, "expected a number > 0, got " + printable(value.dump()));
    return v;
  }
  std::size_t count(const Json& value, const std::string& path, std::size_t min) const {
    if (!value.is_number_integer() || value.get<std::int64_t>() < static_cast<std::int64_t>(min)) {
      refuse(path,
             "expected an integer >= " + std::to_string(min) + ", got " + printable(value.dump()));
    }
    return value.get<std::size_t>();
  }
  std::array<double, 3> triple(const Json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 3) refuse(path, "expected [z, y, x]");
    return {number(value[0], path), number(value[1], path), number(value[2], path)};
  }
  void only_keys(const Json& object, const std::set<std::string>& allowed,
                 const std::string& path) const {
    for (const auto& [key, ignored] : object.items()) {
      if (!allowed.contains(key)) {
        std::string names;
        for (const auto& name : allowed) names += (names.empty() ? "" : ", ") + name;
        refuse(path.empty() ? printable(key) : path + "." + printable(key),
               "unknown key (expected one of " + names + ")");
      }
    }
  }

 private:
  static std::string expected_of(const std::string& path) {
    if (path == "shape") return "[nz, ny, nx]";
    if (path == "dtype") return "\"uint8\" or \"uint16\"";
    if (path == "labels") return "{\"bead\": 2, \"liquid\": 1, \"air\": 0}";
    if (path == "byte_order") return "\"little\" or \"big\"";
    if (path == "voxel_size_m") return "the voxel's edge in m";
    if (path == "file") return "the name of the raw or TIFF file";
    return "a value";
  }
  std::string source_;
};

RegionOfInterest parse_region(const SidecarFields& f, const Json& roi) {
  if (!roi.is_object() || roi.size() != 1) {
    f.refuse("roi", "expected {\"annulus\": {...}} or {\"box\": {...}}");
  }
  if (roi.contains("annulus")) {
    const Json& a = roi["annulus"];
    if (!a.is_object()) f.refuse("roi.annulus", "expected an object");
    f.only_keys(a, {"rp_m", "inner_fraction", "outer_fraction", "axis_yx_m"}, "roi.annulus");
    AnnulusRegion annulus;
    annulus.rp_m = f.positive(f.required(a, "rp_m", "roi.annulus.rp_m"), "roi.annulus.rp_m");
    if (a.contains("inner_fraction")) {
      annulus.inner_fraction = f.number(a["inner_fraction"], "roi.annulus.inner_fraction");
    }
    if (a.contains("outer_fraction")) {
      annulus.outer_fraction = f.number(a["outer_fraction"], "roi.annulus.outer_fraction");
    }
    if (!(annulus.inner_fraction >= 0 && annulus.inner_fraction < annulus.outer_fraction)) {
      f.refuse("roi.annulus", "expected 0 <= inner_fraction < outer_fraction");
    }
    if (a.contains("axis_yx_m")) {
      const Json& axis = a["axis_yx_m"];
      if (!axis.is_array() || axis.size() != 2)
        f.refuse("roi.annulus.axis_yx_m", "expected [y, x]");
      annulus.axis_yx_m = {f.number(axis[0], "roi.annulus.axis_yx_m"),
                           f.number(axis[1], "roi.annulus.axis_yx_m")};
    }
    return annulus;
  }
  if (roi.contains("box")) {
    const Json& b = roi["box"];
    if (!b.is_object()) f.refuse("roi.box", "expected an object");
    f.only_keys(b, {"min", "max"}, "roi.box");
    BoxRegion box;
    for (const auto& [key, bound] :
         {std::pair{"min", &box.min_zyx}, std::pair{"max", &box.max_zyx}}) {
      const std::string path = std::string("roi.box.") + key;
      const Json& value = f.required(b, key, path);
      if (!value.is_array() || value.size() != 3)
        f.refuse(path, "expected voxel indices [z, y, x]");
      for (std::size_t axis = 0; axis < 3; ++axis) (*bound)[axis] = f.count(value[axis], path, 0);
    }
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (box.min_zyx[axis] >= box.max_zyx[axis])
        f.refuse("roi.box", "expected min < max on each axis");
    }
    return box;
  }
  f.refuse("roi", "expected {\"annulus\": {...}} or {\"box\": {...}}");
}

}  // namespace

Sidecar parse_sidecar(const std::string& text, const std::string& source) {
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    std::string message = e.what();
    if (const auto id_end = message.find("] "); message.starts_with("[json.exception.")) {
      message.erase(0, id_end + 2);
    }
    throw InputError(printable(source), "not valid JSON: " + printable(message));
  }
  const SidecarFields f(source);
  if (!root.is_object()) f.refuse("sidecar", "expected a JSON object");
  f.only_keys(root,
              {"file", "shape", "dtype", "voxel_size_m", "labels", "byte_order", "strain",
               "liquid_content", "roi"},
              "");
  Sidecar sidecar;
  const Json& file = f.required(root, "file", "file");
  if (!file.is_string() || file.get<std::string>().empty())
    f.refuse("file", "expected a file name");
  sidecar.file = file.get<std::string>();

  const Json& shape = f.required(root, "shape", "shape");
  if (!shape.is_array() || shape.size() != 3) f.refuse("shape", "expected [nz, ny, nx]");
  sidecar.shape = {f.count(shape[0], "shape", 1), f.count(shape[1], "shape", 1),
                   f.count(shape[2], "shape", 1)};

  const Json& dtype = f.required(root, "dtype", "dtype");
  if (dtype == "uint8") {
    sidecar.dtype = VoxelType::uint8;
  } else if (dtype == "uint16") {
    sidecar.dtype = VoxelType::uint16;
  } else {
    f.refuse("dtype", "expected \"uint8\" or \"uint16\", got " + printable(dtype.dump()));
  }
  sidecar.voxel_size_m =
      f.positive(f.required(root, "voxel_size_m", "voxel_size_m"), "voxel_size_m");

  const Json& labels = f.required(root, "labels", "labels");
  if (!labels.is_object()) f.refuse("labels", "expected {\"bead\": 2, \"liquid\": 1, \"air\": 0}");
  f.only_keys(labels, {"bead", "liquid", "air"}, "labels");
  const std::size_t largest = sidecar.dtype == VoxelType::uint8
                                  ? std::numeric_limits<std::uint8_t>::max()
                                  : std::numeric_limits<std::uint16_t>::max();
  for (const auto& [key, value] :
       {std::pair{"bead", &sidecar.labels.bead}, std::pair{"liquid", &sidecar.labels.liquid},
        std::pair{"air", &sidecar.labels.air}}) {
    const std::string path = std::string("labels.") + key;
    const std::size_t label = f.count(f.required(labels, key, path), path, 0);
    if (label > largest) {
      f.refuse(path,
               "label " + std::to_string(label) + " does not fit in " + dtype.get<std::string>());
    }
    *value = static_cast<std::uint32_t>(label);
  }
  const PhaseLabels& l = sidecar.labels;
  if (l.bead == l.liquid || l.bead == l.air || l.liquid == l.air) {
    f.refuse("labels", "bead, liquid and air need three different values");
  }

  const Json& order = f.required(root, "byte_order", "byte_order");
  if (order == "little" || order == "big") {
    sidecar.little_endian = order == "little";
  } else {
    f.refuse("byte_order", "expected \"little\" or \"big\", got " + printable(order.dump()));
  }

  if (root.contains("strain")) sidecar.metadata.strain = f.number(root["strain"], "strain");
  if (root.contains("liquid_content")) {
    const double epsilon = f.number(root["liquid_content"], "liquid_content");
    if (!(epsilon >= 0)) f.refuse("liquid_content", "expected a number >= 0");
    sidecar.metadata.liquid_content = epsilon;
  }
  if (root.contains("roi")) sidecar.metadata.region = parse_region(f, root["roi"]);
  if (const auto* box = std::get_if<BoxRegion>(&sidecar.metadata.region)) {
    const std::array<std::size_t, 3> extent{sidecar.shape.nz, sidecar.shape.ny, sidecar.shape.nx};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (box->max_zyx[axis] > extent[axis]) f.refuse("roi.box.max", "beyond the volume's shape");
    }
  }
  return sidecar;
}

Sidecar read_sidecar(const std::filesystem::path& path) {
  const std::optional<std::string> text = read_whole_file(path);
  if (!text) throw InputError(printable(path.string()), "cannot open the sidecar");
  return parse_sidecar(*text, path.string());
}

std::string sidecar_json(const Sidecar& sidecar) {
  nlohmann::ordered_json out;
  out["file"] = sidecar.file.string();
  out["shape"] = {sidecar.shape.nz, sidecar.shape.ny, sidecar.shape.nx};
  out["dtype"] = sidecar.dtype == VoxelType::uint8 ? "uint8" : "uint16";
  out["voxel_size_m"] = sidecar.voxel_size_m;
  out["labels"] = {{"bead", sidecar.labels.bead},
                   {"liquid", sidecar.labels.liquid},
                   {"air", sidecar.labels.air}};
  out["byte_order"] = sidecar.little_endian ? "little" : "big";
  if (sidecar.metadata.strain) out["strain"] = *sidecar.metadata.strain;
  if (sidecar.metadata.liquid_content) out["liquid_content"] = *sidecar.metadata.liquid_content;
  if (const auto* annulus = std::get_if<AnnulusRegion>(&sidecar.metadata.region)) {
    nlohmann::ordered_json a{{"rp_m", annulus->rp_m},
                             {"inner_fraction", annulus->inner_fraction},
                             {"outer_fraction", annulus->outer_fraction}};
    if (annulus->axis_yx_m) a["axis_yx_m"] = *annulus->axis_yx_m;
    out["roi"] = {{"annulus", a}};
  } else if (const auto* box = std::get_if<BoxRegion>(&sidecar.metadata.region)) {
    out["roi"] = {{"box", {{"min", box->min_zyx}, {"max", box->max_zyx}}}};
  }
  return out.dump(2) + "\n";
}

}  // namespace meniscus::morphology
