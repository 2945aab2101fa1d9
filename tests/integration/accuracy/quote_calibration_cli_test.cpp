// `meniscus submit --quote` prices with this machine's cached calibration and says which one: a
// hand-written calibration whose base CPU cost is 3x the shipped one triples the quote of a dry
// scene, and a calibration of another machine, or none, leaves the shipped coefficients.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "meniscus/accuracy/calibration_cache.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/proto/json.hpp"

namespace meniscus {
namespace {

namespace fs = std::filesystem;

struct Output {
  int status = -1;
  std::string text;  // stdout
};

// The CLI with MENISCUS_CALIBRATION pointing at `calibration`; stderr is kept in `log`.
Output quote_with(const fs::path& calibration, const std::string& flags, const fs::path& log) {
  const std::string command = "MENISCUS_CALIBRATION='" + calibration.string() + "' " +
                              MENISCUS_CLI_PATH + " submit " + MENISCUS_EXAMPLES_DIR +
                              "/scenes/dry-accuracy.json --quote " + flags + " 2> '" +
                              log.string() + "'";
  Output out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    out.text.append(buffer, n);
  out.status = ::pclose(pipe);
  return out;
}

v1::Quote parsed(const Output& out) {
  EXPECT_EQ(out.status, 0) << out.text;
  v1::Quote quote;
  EXPECT_TRUE(proto::from_json(out.text, quote, proto::UnknownFields::kRejected).ok()) << out.text;
  return quote;
}

class QuoteCalibration : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("meniscus-quote-calibration-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // This machine's calibration with the shipped effect factors and 3x the base cost.
  static v1::CostCalibration three_times_shipped() {
    const auto shipped = accuracy::default_model();
    const auto machine = accuracy::this_machine();
    v1::CostCalibration c;
    c.set_machine(machine.machine);
    c.set_cpu_model(machine.cpu_model);
    c.set_measured_unix_s(1'800'000'000);
    c.set_cpu_s_per_particle_step(3 * shipped.cpu_s_per_particle_step());
    c.set_capillary_cost_factor(shipped.capillary_cost_factor());
    c.set_viscous_bridge_cost_factor(shipped.viscous_bridge_cost_factor());
    c.set_rolling_resistance_cost_factor(shipped.rolling_resistance_cost_factor());
    return c;
  }

  fs::path dir_;
};

TEST_F(QuoteCalibration, CachedCalibrationOfThisMachinePricesTheQuote) {
  const auto calibration = three_times_shipped();
  const fs::path cache = dir_ / "calibration.json";
  accuracy::save_cached_calibration(cache, calibration);
  const fs::path log = dir_ / "stderr.txt";

  const v1::Quote shipped = parsed(quote_with(dir_ / "none.json", "--json", log));
  EXPECT_EQ(shipped.calibration(), accuracy::kShippedCoefficients);
  const v1::Quote priced = parsed(quote_with(cache, "--json", log));
  EXPECT_EQ(priced.calibration(), accuracy::describe(calibration));
  EXPECT_NEAR(priced.predicted_cpu_s(), 3 * shipped.predicted_cpu_s(),
              1e-9 * shipped.predicted_cpu_s());
  EXPECT_EQ(priced.particles(), shipped.particles());  // the same configuration, three times dearer

  const Output text = quote_with(cache, "", log);
  EXPECT_EQ(text.status, 0);
  EXPECT_NE(text.text.find("calibration: " + accuracy::describe(calibration)), std::string::npos)
      << text.text;
}

TEST_F(QuoteCalibration, CalibrationOfAnotherMachineIsIgnoredAndSaid) {
  auto other = three_times_shipped();
  other.set_machine("another-host");
  const fs::path cache = dir_ / "calibration.json";
  accuracy::save_cached_calibration(cache, other);
  const fs::path log = dir_ / "stderr.txt";

  const Output text = quote_with(cache, "", log);
  EXPECT_EQ(text.status, 0);
  EXPECT_NE(text.text.find(std::string("calibration: ") + accuracy::kShippedCoefficients),
            std::string::npos)
      << text.text;
  const v1::Quote quote = parsed(quote_with(cache, "--json", log));
  EXPECT_EQ(quote.calibration(), accuracy::kShippedCoefficients);
  const v1::Quote none = parsed(quote_with(dir_ / "none.json", "--json", log));
  EXPECT_EQ(quote.predicted_cpu_s(), none.predicted_cpu_s());
}

}  // namespace
}  // namespace meniscus
