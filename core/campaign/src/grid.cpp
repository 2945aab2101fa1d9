#include "meniscus/campaign/grid.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "meniscus/common/error.hpp"
#include "meniscus/scene/derive.hpp"
#include "scene_field.hpp"

namespace meniscus::campaign {
namespace {

using google::protobuf::Value;

// Scene fields that the named axes set: another axis naming them would fight over the state.
struct OwnedField {
  const char* path;
  const char* axis;
};
constexpr OwnedField kOwnedFields[] = {
    {"shear.inertial_number", kInertialNumber},
    {"shear.shear_rate_per_s", kInertialNumber},
    {"shear.reduced_pressure", kReducedPressure},
    {"shear.normal_stress_pa", kReducedPressure},
    {"effects.capillary.liquid_content", kLiquidContent},
    {"effects.capillary.bridge_volume_m3", kLiquidContent},
};

// One value of the P* axis: a number, or dry (no P*).
struct PressureValue {
  std::optional<double> reduced_pressure;
  bool dry() const { return !reduced_pressure; }
};

struct FieldAxis {
  detail::SceneField field;
  std::vector<Value> values;
};

struct Axes {
  std::vector<double> inertial_numbers;
  std::vector<PressureValue> pressures;
  std::vector<double> liquid_contents;
  std::vector<FieldAxis> fields;  // by name
};

std::string axis_field(const std::string& axis) {
  return "grid." + axis;
}
std::string item_field(const std::string& axis, std::size_t i) {
  return axis_field(axis) + "[" + std::to_string(i) + "]";
}

const google::protobuf::ListValue& axis_list(const std::string& axis, const Value& value) {
  if (value.kind_case() != Value::kListValue || value.list_value().values_size() == 0)
    throw InputError(axis_field(axis), "must be a non-empty list of values");
  return value.list_value();
}

double positive_number(const std::string& axis, std::size_t i, const Value& value,
                       bool zero_allowed) {
  const bool number = value.kind_case() == Value::kNumberValue;
  const double x = number ? value.number_value() : 0;
  if (!number || !std::isfinite(x) || x < 0 || (x == 0 && !zero_allowed))
    throw InputError(item_field(axis, i), std::string("must be a ") +
                                              (zero_allowed ? "non-negative" : "positive") +
                                              " number (got " + detail::value_text(value) + ")");
  return x;
}

std::vector<double> number_axis(const std::string& axis, const Value& value, bool zero_allowed) {
  std::vector<double> numbers;
  const auto& list = axis_list(axis, value);
  for (int i = 0; i < list.values_size(); ++i)
    numbers.push_back(positive_number(axis, i, list.values(i), zero_allowed));
  return numbers;
}

std::vector<PressureValue> pressure_axis(const Value& value) {
  std::vector<PressureValue> pressures;
  const auto& list = axis_list(kReducedPressure, value);
  for (int i = 0; i < list.values_size(); ++i) {
    const Value& item = list.values(i);
    if (item.kind_case() == Value::kStringValue && item.string_value() == kDryValue)
      pressures.push_back({});
    else if (item.kind_case() == Value::kNumberValue)
      pressures.push_back({positive_number(kReducedPressure, i, item, false)});
    else
      throw InputError(
          item_field(kReducedPressure, i),
          "must be a positive number or \"dry\" (got " + detail::value_text(item) + ")");
  }
  return pressures;
}

FieldAxis field_axis(const std::string& axis, const Value& value) {
  for (const auto& owned : kOwnedFields)
    if (axis == owned.path)
      throw InputError(axis_field(axis), std::string("set by the axis grid.") + owned.axis);
  if (axis == "name") throw InputError(axis_field(axis), "cells are named by the campaign");
  FieldAxis out{detail::find_scene_field(axis, axis_field(axis)), {}};
  const auto& list = axis_list(axis, value);
  v1::Scene scratch;  // every value checked against the field's type before any cell exists
  for (int i = 0; i < list.values_size(); ++i) {
    detail::set_scene_field(scratch, out.field, list.values(i), item_field(axis, i));
    out.values.push_back(list.values(i));
  }
  return out;
}

Axes parse_axes(const google::protobuf::Struct& grid) {
  Axes axes;
  const std::map<std::string, Value> sorted(grid.fields().begin(), grid.fields().end());
  for (const auto& [axis, value] : sorted) {
    if (axis == kInertialNumber)
      axes.inertial_numbers = number_axis(axis, value, false);
    else if (axis == kReducedPressure)
      axes.pressures = pressure_axis(value);
    else if (axis == kLiquidContent)
      axes.liquid_contents = number_axis(axis, value, true);
    else
      axes.fields.push_back(field_axis(axis, value));
  }
  return axes;
}

bool is_wet(const v1::Scene& scene) {
  return scene.effects().has_capillary();
}

void set_reduced_pressure(v1::Scene& scene, double reduced_pressure) {
  scene.mutable_shear()->clear_normal_stress_pa();
  scene.mutable_shear()->set_reduced_pressure(reduced_pressure);
}

void set_liquid_content(v1::Scene& scene, double liquid_content) {
  auto& capillary = *scene.mutable_effects()->mutable_capillary();
  capillary.clear_bridge_volume_m3();
  capillary.set_liquid_content(liquid_content);
}

void make_dry(v1::Scene& scene, double normal_stress_pa) {
  scene.mutable_effects()->clear_capillary();
  scene.mutable_effects()->clear_viscous_bridge();
  scene.mutable_shear()->clear_reduced_pressure();
  scene.mutable_shear()->set_normal_stress_pa(normal_stress_pa);
}

// The grid's "dry" rule (grid.hpp): the base's sigma_n, else that of the largest numeric P*,
// derived by the scene planner so that F0 is computed in one place.
double dry_normal_stress(const v1::Scene& base, const Axes& axes) {
  if (base.shear().has_normal_stress_pa()) return base.shear().normal_stress_pa();
  std::optional<double> reduced_pressure;
  for (const auto& p : axes.pressures)
    if (p.reduced_pressure)
      reduced_pressure = std::max(reduced_pressure.value_or(0), *p.reduced_pressure);
  if (!reduced_pressure && base.shear().has_reduced_pressure())
    reduced_pressure = base.shear().reduced_pressure();
  if (!reduced_pressure || !is_wet(base))
    throw InputError(item_field(kReducedPressure, 0),
                     "\"dry\" needs a normal stress: a numeric P* with a liquid, or "
                     "base_scene.shear.normal_stress_pa");
  v1::Scene wet = base;
  wet.clear_accuracy();  // the planner needs knobs; sigma_n does not depend on them
  if (!wet.grains().has_count()) wet.mutable_grains()->set_count(250);
  if (!wet.run().has_strain()) wet.mutable_run()->set_strain(2);
  if (!axes.inertial_numbers.empty())
    wet.mutable_shear()->set_inertial_number(axes.inertial_numbers[0]);
  if (!axes.liquid_contents.empty()) set_liquid_content(wet, axes.liquid_contents[0]);
  set_reduced_pressure(wet, *reduced_pressure);
  try {
    return scene::plan_run(wet, 1).normal_stress_pa;
  } catch (const InputError& e) {
    throw InputError(item_field(kReducedPressure, 0),
                     std::string("cannot derive the dry cells' sigma_n: ") + e.what());
  }
}

void check_axes_fit(const v1::Scene& base, const Axes& axes) {
  if (is_wet(base)) return;
  for (std::size_t i = 0; i < axes.pressures.size(); ++i)
    if (!axes.pressures[i].dry())
      throw InputError(item_field(kReducedPressure, i),
                       "a P* needs a liquid: the base scene has no effects.capillary (or the "
                       "sample no liquid)");
  if (!axes.liquid_contents.empty())
    throw InputError(axis_field(kLiquidContent),
                     "needs a liquid: the base scene has no effects.capillary (or the sample no "
                     "liquid)");
}

Value number_value(double x) {
  Value v;
  v.set_number_value(x);
  return v;
}

Value string_value(const std::string& text) {
  Value v;
  v.set_string_value(text);
  return v;
}

// The other axes' values of one cell: an odometer over their lists, last axis fastest.
class FieldCombinations {
 public:
  explicit FieldCombinations(const std::vector<FieldAxis>& axes)
      : axes_(axes), positions_(axes.size(), 0) {}
  void apply(v1::Scene& scene, google::protobuf::Struct& grid) const {
    for (std::size_t a = 0; a < axes_.size(); ++a) {
      const Value& value = axes_[a].values[positions_[a]];
      detail::set_scene_field(scene, axes_[a].field, value, axis_field(axes_[a].field.path));
      (*grid.mutable_fields())[axes_[a].field.path] = value;
    }
  }
  bool next() {
    for (std::size_t a = axes_.size(); a-- > 0;) {
      if (++positions_[a] < axes_[a].values.size()) return true;
      positions_[a] = 0;
    }
    return false;
  }

 private:
  const std::vector<FieldAxis>& axes_;
  std::vector<std::size_t> positions_;
};

template <class T>
std::vector<std::optional<T>> or_base(const std::vector<T>& values) {
  if (values.empty()) return {std::nullopt};
  return {values.begin(), values.end()};
}

int axis_rank(const std::string& axis) {
  if (axis == kInertialNumber) return 0;
  if (axis == kReducedPressure) return 1;
  if (axis == kLiquidContent) return 2;
  return 3;
}

std::string axis_label(const std::string& axis) {
  if (axis == kInertialNumber) return "I";
  if (axis == kReducedPressure) return "P*";
  if (axis == kLiquidContent) return "liquid content";
  return axis;
}

}  // namespace

std::vector<std::string> grid_axes(const std::vector<const google::protobuf::Struct*>& grids) {
  std::set<std::string> present;
  for (const auto* grid : grids)
    for (const auto& [axis, value] : grid->fields()) present.insert(axis);
  std::vector<std::string> axes;
  for (const char* named : {kReducedPressure, kLiquidContent, kInertialNumber})
    if (present.erase(named) > 0) axes.push_back(named);
  axes.insert(axes.end(), present.begin(), present.end());  // std::set: by name
  return axes;
}

std::string cell_label(const google::protobuf::Struct& grid) {
  std::vector<std::string> axes;
  for (const auto& [axis, value] : grid.fields()) axes.push_back(axis);
  std::sort(axes.begin(), axes.end(), [](const std::string& a, const std::string& b) {
    return std::pair(axis_rank(a), a) < std::pair(axis_rank(b), b);
  });
  std::string label;
  for (const auto& axis : axes) {
    const Value& value = grid.fields().at(axis);
    if (!label.empty()) label += ", ";
    label += axis_label(axis) + " = " +
             (value.kind_case() == Value::kStringValue ? value.string_value()
                                                       : detail::value_text(value));
  }
  return label;
}

std::vector<Cell> expand_grid(const v1::Campaign& campaign, const v1::Scene& base) {
  const Axes axes = parse_axes(campaign.grid());
  check_axes_fit(base, axes);
  const bool has_dry = std::any_of(axes.pressures.begin(), axes.pressures.end(),
                                   [](const PressureValue& p) { return p.dry(); });
  const double dry_stress = has_dry ? dry_normal_stress(base, axes) : 0;

  std::vector<std::optional<PressureValue>> pressures = or_base(axes.pressures);
  std::vector<Cell> cells;
  for (const auto& pressure : pressures) {
    const bool dry = pressure && pressure->dry();
    const auto liquid_contents =
        dry ? std::vector<std::optional<double>>{std::nullopt} : or_base(axes.liquid_contents);
    for (const auto& liquid_content : liquid_contents) {
      for (const auto& inertial_number : or_base(axes.inertial_numbers)) {
        FieldCombinations combinations(axes.fields);
        do {
          Cell cell;
          cell.index = static_cast<std::uint32_t>(cells.size());
          cell.scene = base;
          auto& grid = *cell.grid.mutable_fields();
          if (pressure && dry) {
            make_dry(cell.scene, dry_stress);
            grid[kReducedPressure] = string_value(kDryValue);
          } else if (pressure) {
            set_reduced_pressure(cell.scene, *pressure->reduced_pressure);
            grid[kReducedPressure] = number_value(*pressure->reduced_pressure);
          }
          if (liquid_content) {
            set_liquid_content(cell.scene, *liquid_content);
            grid[kLiquidContent] = number_value(*liquid_content);
          }
          if (inertial_number) {
            cell.scene.mutable_shear()->clear_shear_rate_per_s();
            cell.scene.mutable_shear()->set_inertial_number(*inertial_number);
            grid[kInertialNumber] = number_value(*inertial_number);
          }
          combinations.apply(cell.scene, cell.grid);
          const std::string label = cell_label(cell.grid);
          cell.scene.set_name(base.name().empty() || label.empty() ? base.name() + label
                                                                   : base.name() + ": " + label);
          cells.push_back(std::move(cell));
        } while (combinations.next());
      }
    }
  }
  return cells;
}

}  // namespace meniscus::campaign
