#include "tomography_requests.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "meniscus/common/printable.hpp"
#include "meniscus/storage/tomography_store.hpp"
#include "refusal.hpp"

namespace meniscus::daemon {
namespace {

constexpr int kMaxClasses = 64;
constexpr int kMaxWarnings = 64;
constexpr std::uint32_t kMaxListLimit = 10000;

void refuse(const std::string& message, const std::string& field) {
  throw Refusal(v1::Error::INVALID_ARGUMENT, message, field);
}

void check_amount(double value, const std::string& field) {
  if (!std::isfinite(value) || value < 0) refuse(field + " must be a finite number >= 0", field);
}

void check_fraction(double value, const std::string& field) {
  if (!(value >= 0 && value <= 1)) refuse(field + " must be within [0, 1]", field);
}

void check(const v1::TomographyMorphology& m) {
  check_text(m.file(), kMaxNameLength, "file");
  if (m.file().empty()) refuse("a tomography needs its volume's file name", "file");
  check_text(m.name(), kMaxNameLength, "name");
  check_text(m.material(), kMaxNameLength, "material");
  if (m.has_liquid_content()) check_fraction(m.liquid_content(), "liquid_content");
  check_fraction(m.measured_liquid_content(), "measured_liquid_content");
  if (m.has_strain()) check_amount(m.strain(), "strain");
  if (!(std::isfinite(m.voxel_size_m()) && m.voxel_size_m() > 0)) {
    refuse("voxel_size_m must be a finite length > 0", "voxel_size_m");
  }
  if (m.classes_size() > kMaxClasses) {
    refuse("at most " + std::to_string(kMaxClasses) + " classes", "classes");
  }
  for (const v1::MorphologyClass& c : m.classes()) {
    check_text(c.name(), kMaxNameLength, "classes.name");
    if (c.name().empty()) refuse("every class needs a name", "classes.name");
    check_amount(c.count(), "classes.count");
    check_fraction(c.frequency(), "classes.frequency");
    check_amount(c.volume_m3(), "classes.volume_m3");
  }
  if (m.warnings_size() > kMaxWarnings) {
    refuse("at most " + std::to_string(kMaxWarnings) + " warnings", "warnings");
  }
  for (const std::string& warning : m.warnings()) check_text(warning, 1000, "warnings");
}

}  // namespace

TomographyRequests::TomographyRequests(const std::string& db_path, storage::Writer& writer)
    : writer_(writer), reader_(storage::Database::open(db_path)) {}

bool TomographyRequests::handle(const v1::Request& request, const Caller& caller,
                                v1::Reply& reply) {
  switch (request.body_case()) {
    case v1::Request::kPutTomography: {
      const v1::TomographyMorphology& morphology = request.put_tomography().morphology();
      check(morphology);
      *reply.mutable_put_tomography()->mutable_stored() = writer_.run([&](storage::Database& db) {
        return storage::TomographyStore(db).put(morphology, caller.name);
      });
      spdlog::info("tomography {} ({}) stored by {}", printable(morphology.file()),
                   printable(morphology.name()), caller.name);
      return true;
    }
    case v1::Request::kListTomographies: {
      const v1::ListTomographies& list = request.list_tomographies();
      check_text(list.material(), kMaxNameLength, "material");
      if (list.limit() > kMaxListLimit) {
        refuse("limit must be at most " + std::to_string(kMaxListLimit), "limit");
      }
      storage::TomographyFilter filter;
      if (list.has_liquid_content()) filter.liquid_content = list.liquid_content();
      filter.material = list.material();
      filter.limit = list.limit();
      v1::ListTomographiesReply& listed =
          *reply.mutable_list_tomographies();  // set even when empty
      for (auto& stored : storage::TomographyStore(reader_).list(filter))
        *listed.add_tomographies() = std::move(stored);
      return true;
    }
    default:
      return false;
  }
}

}  // namespace meniscus::daemon
