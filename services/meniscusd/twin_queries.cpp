#include "twin_queries.hpp"

#include <algorithm>
#include <cmath>

#include "meniscus/storage/twin_store.hpp"
#include "meniscus/twin/stored_points.hpp"
#include "refusal.hpp"

namespace meniscus::daemon {
namespace {

constexpr std::uint32_t kDefaultLimit = 1000;
constexpr std::uint32_t kMaxLimit = 100000;

std::uint32_t limit_of(std::uint32_t asked) {
  return asked == 0 ? kDefaultLimit : std::min(asked, kMaxLimit);
}

template <class T>
std::optional<T> optional_of(bool present, T value) {
  return present ? std::optional<T>(value) : std::nullopt;
}

}  // namespace

TwinQueries::TwinQueries(const std::string& db_path) : reader_(storage::Database::open(db_path)) {}

bool TwinQueries::handle(const v1::Request& request, v1::Reply& reply) {
  switch (request.body_case()) {
    case v1::Request::kListComparisons:
      *reply.mutable_list_comparisons() = list_comparisons(request.list_comparisons());
      return true;
    case v1::Request::kListSteadyStates:
      *reply.mutable_list_steady_states() = list_steady_states(request.list_steady_states());
      return true;
    default:
      return false;
  }
}

v1::ListComparisonsReply TwinQueries::list_comparisons(const v1::ListComparisons& list) {
  check_row_id(list.run_id(), "run", "run_id");
  v1::ListComparisonsReply reply;
  for (auto& c : storage::TwinStore(reader_).comparisons(list.run_id(), limit_of(list.limit())))
    *reply.add_comparisons() = std::move(c);
  return reply;
}

v1::ListSteadyStatesReply TwinQueries::list_steady_states(const v1::ListSteadyStates& list) {
  if (!list.source().empty() && list.source() != "experiment" && list.source() != "simulation")
    throw Refusal(v1::Error::INVALID_ARGUMENT,
                  "source is '" + list.source() + "': experiment, simulation or empty", "source");
  storage::SteadyStateFilter filter;
  filter.source = list.source();
  filter.min_inertial_number =
      optional_of(list.has_min_inertial_number(), list.min_inertial_number());
  filter.max_inertial_number =
      optional_of(list.has_max_inertial_number(), list.max_inertial_number());
  filter.min_reduced_pressure =
      optional_of(list.has_min_reduced_pressure(), list.min_reduced_pressure());
  filter.max_reduced_pressure =
      optional_of(list.has_max_reduced_pressure(), list.max_reduced_pressure());
  check_row_id(list.run_id(), "run", "run_id");
  filter.run_id = list.run_id();
  filter.limit = kMaxLimit;  // the material filters below apply after SQL
  const auto rows = storage::TwinStore(reader_).steady_states(filter);
  v1::ListSteadyStatesReply reply;
  const std::uint32_t limit = limit_of(list.limit());
  for (const auto& row : rows) {
    const auto point = twin::steady_point(row);
    if (!point) continue;
    const double eps = point->material.liquid_content;
    if (list.has_liquid_content()) {
      const double wanted = list.liquid_content();
      if (wanted == 0 ? eps != 0 : std::abs(eps - wanted) > 0.1 * wanted) continue;
    }
    if (point->material_name.find(list.material()) == std::string::npos) continue;
    if (static_cast<std::uint32_t>(reply.steady_states_size()) >= limit) break;
    v1::SteadyStateRecord& record = *reply.add_steady_states();
    record.set_steady_state_id(static_cast<std::uint64_t>(row.steady_state_id));
    record.set_source(row.source);
    record.set_run_id(row.run_id);
    record.set_job_id(row.job_id);
    record.set_material_name(point->material_name);
    record.set_liquid_content(eps);
    record.set_friction(point->material.friction);
    record.set_diameter_m(point->material.diameter_m);
    v1::SteadyValues& values = *record.mutable_values();
    values.set_mu_eff(row.mu_eff);
    values.set_mu_eff_err(row.mu_eff_err);
    values.set_solid_fraction(row.solid_fraction);
    values.set_solid_fraction_err(row.solid_fraction_err);
    values.set_inertial_number(row.inertial_number);
    if (point->reduced_pressure) values.set_reduced_pressure(*point->reduced_pressure);
  }
  return reply;
}

}  // namespace meniscus::daemon
