// PutTomography and ListTomographies as the daemon answers them: a stored volume belongs to its
// caller, bad values are refused by field, and the list filters.
#include "tomography_requests.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/storage/schema.hpp"
#include "refusal.hpp"
#include "temp_database.hpp"

namespace meniscus::daemon {
namespace {

v1::Request put(double measured_liquid_content, double voxel_size_m) {
  v1::Request request;
  v1::TomographyMorphology& m = *request.mutable_put_tomography()->mutable_morphology();
  m.set_file("ps500-w0.03.json");
  m.set_liquid_content(0.03);
  m.set_measured_liquid_content(measured_liquid_content);
  m.set_voxel_size_m(voxel_size_m);
  m.set_beads(100);
  v1::MorphologyClass& bridge = *m.add_classes();
  bridge.set_name("bridge");
  bridge.set_count(10);
  bridge.set_frequency(1);
  return request;
}

std::string refused_field(TomographyRequests& requests, const v1::Request& request) {
  v1::Reply reply;
  try {
    requests.handle(request, Caller{"lab", v1::ROLE_ACQUISITION, true}, reply);
  } catch (const Refusal& refusal) {
    EXPECT_EQ(refusal.code(), v1::Error::INVALID_ARGUMENT);
    return refusal.field();
  }
  return "";
}

TEST(TomographyRequests, StoresForTheCallerAndLists) {
  storage::testing::TempDatabase file;
  storage::open_and_migrate(file.path());
  storage::Writer writer(file.path());
  TomographyRequests requests(file.path(), writer);
  v1::Reply reply;
  ASSERT_TRUE(requests.handle(put(0.029, 10e-6), Caller{"lab", v1::ROLE_ACQUISITION, true}, reply));
  EXPECT_EQ(reply.put_tomography().stored().client(), "lab");
  EXPECT_EQ(reply.put_tomography().stored().morphology().classes(0).name(), "bridge");

  v1::Request list;
  list.mutable_list_tomographies()->set_liquid_content(0.03);
  v1::Reply listed;
  ASSERT_TRUE(requests.handle(list, Caller{"viewer", v1::ROLE_READER, true}, listed));
  ASSERT_EQ(listed.list_tomographies().tomographies_size(), 1);
  list.mutable_list_tomographies()->set_liquid_content(0.075);
  listed.Clear();
  requests.handle(list, Caller{"viewer", v1::ROLE_READER, true}, listed);
  EXPECT_TRUE(listed.has_list_tomographies());
  EXPECT_EQ(listed.list_tomographies().tomographies_size(), 0);

  v1::Request other;
  other.mutable_ping();
  EXPECT_FALSE(requests.handle(other, Caller{"lab", v1::ROLE_ADMIN, true}, reply));
  writer.stop();
}

TEST(TomographyRequests, RefusesMeaninglessValuesByField) {
  storage::testing::TempDatabase file;
  storage::open_and_migrate(file.path());
  storage::Writer writer(file.path());
  TomographyRequests requests(file.path(), writer);
  EXPECT_EQ(refused_field(requests, put(1.5, 10e-6)), "measured_liquid_content");
  EXPECT_EQ(refused_field(requests, put(0.03, 0)), "voxel_size_m");
  EXPECT_EQ(refused_field(requests, put(0.03, std::nan(""))), "voxel_size_m");
  v1::Request no_file = put(0.03, 10e-6);
  no_file.mutable_put_tomography()->mutable_morphology()->clear_file();
  EXPECT_EQ(refused_field(requests, no_file), "file");
  v1::Request bad_class = put(0.03, 10e-6);
  bad_class.mutable_put_tomography()->mutable_morphology()->mutable_classes(0)->set_frequency(2);
  EXPECT_EQ(refused_field(requests, bad_class), "classes.frequency");
  v1::Request big_limit;
  big_limit.mutable_list_tomographies()->set_limit(1u << 30);
  EXPECT_EQ(refused_field(requests, big_limit), "limit");
  writer.stop();
}

}  // namespace
}  // namespace meniscus::daemon
