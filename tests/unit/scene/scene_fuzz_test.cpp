// Fuzz-like scene test: randomly perturbed scenes (random fields set, out-of-range and odd values)
// each give either a valid run or a clear error (InputError naming a field, or NumericalError
// saying what diverged), never a crash, another exception type or a hang. Runs are kept tiny
// (few grains, short strain, capped preparation) so that 200 scenes take well under a minute.
#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "meniscus/common/error.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace {

// A valid tiny scene, then one to four random edits; each edit replaces a field's value by a
// random choice among valid, boundary and invalid values, or drops the field, or adds junk.
struct Field {
  const char* path;
  std::vector<std::string> values;
};

const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      {"grains.count", {"60", "0", "-5", "49", "1e9", "\"many\"", "64.5"}},
      {"grains.diameter_m", {"0.0005", "0", "-1", "1e-9", "1", "null"}},
      {"grains.polydispersity", {"0", "0.3", "0.5", "0.7", "-0.1"}},
      {"grains.density_kg_m3", {"1050", "0", "-3", "1e6"}},
      {"material.young_modulus_pa", {"3.4e9", "0", "-1", "1e300"}},
      {"material.poisson_ratio", {"0.35", "0.5", "-0.2", "0"}},
      {"material.friction", {"0.09", "0", "1", "-1", "20"}},
      {"material.restitution", {"0.5", "0", "1", "1.2", "0.001"}},
      {"material.stiffness_level", {"1e4", "1", "1e3", "-1e4", "1e12"}},
      {"shear.inertial_number", {"0.05", "0", "0.5", "2", "1e-7", "-0.1"}},
      {"shear.normal_stress_pa", {"129.4", "0", "-10", "1e-9", "1e7"}},
      {"shear.shear_rate_per_s", {"10", "-1", "0"}},
      {"shear.reduced_pressure", {"1", "0", "-1"}},
      {"shear.solid_fraction", {"0.6", "0.2", "0.9"}},
      {"run.strain", {"0.005", "0", "-1", "1e9"}},
      {"run.timestep_fraction", {"0.05", "0.25", "0.26", "0", "-0.1"}},
      {"run.timestep_s", {"1e-7", "1", "0", "-1e-6"}},
      {"run.sample_every_strain", {"0.001", "0", "1", "-0.1"}},
      {"run.skin_over_d", {"0.1", "0", "5"}},
      {"run.seed", {"1", "0", "4294967295", "-1"}},
      {"preparation.initial_solid_fraction", {"0.3", "0.72", "0.01", "0.95"}},
      {"effects.capillary",
       {R"({"surface_tension_n_m": 0.0206, "liquid_content": 0.03})",
        R"({"surface_tension_n_m": 0.0206})", R"({"liquid_content": 0.03})",
        R"({"surface_tension_n_m": -1, "liquid_content": 0.03})",
        R"({"surface_tension_n_m": 0.0206, "liquid_content": 0.03, "law": "laplace"})",
        R"({"surface_tension_n_m": 0.0206, "bridge_volume_m3": 1e-3})"}},
      {"effects.viscous_bridge", {R"({"viscosity_pa_s": 0.05})", R"({"viscosity_pa_s": -1})"}},
      {"effects.rolling_resistance", {R"({"coefficient": 0.05})", R"({"coefficient": 2})"}},
      {"effects.gravity", {R"({"acceleration_m_s2": [0, -9.81, 0]})"}},
      {"junk", {"1", R"({"a": 2})"}},
  };
  return table;
}

// The scene as nested maps of raw JSON values, printed back as JSON.
struct Node {
  std::vector<std::pair<std::string, std::string>> leaves;
  std::vector<std::pair<std::string, Node>> children;
  void set(const std::string& path, const std::string& value) {
    const auto dot = path.find('.');
    if (dot == std::string::npos) {
      for (auto& [k, v] : leaves)
        if (k == path) {
          v = value;
          return;
        }
      leaves.emplace_back(path, value);
      return;
    }
    const std::string head = path.substr(0, dot);
    for (auto& [k, child] : children)
      if (k == head) return child.set(path.substr(dot + 1), value);
    children.emplace_back(head, Node{});
    children.back().second.set(path.substr(dot + 1), value);
  }
  void drop(const std::string& path) {
    const auto dot = path.find('.');
    if (dot == std::string::npos) {
      std::erase_if(leaves, [&](const auto& kv) { return kv.first == path; });
      return;
    }
    for (auto& [k, child] : children)
      if (k == path.substr(0, dot)) child.drop(path.substr(dot + 1));
  }
  std::string json() const {
    std::string out = "{";
    bool first = true;
    for (const auto& [k, v] : leaves) {
      out += (first ? "\"" : ", \"") + k + "\": " + v;
      first = false;
    }
    for (const auto& [k, child] : children) {
      out += (first ? "\"" : ", \"") + k + "\": " + child.json();
      first = false;
    }
    return out + "}";
  }
};

Node base_scene() {
  Node n;
  n.set("name", "\"fuzz\"");
  n.set("grains.count", "60");
  n.set("grains.diameter_m", "0.0005");
  n.set("grains.polydispersity", "0.05");
  n.set("grains.density_kg_m3", "1050");
  n.set("material.young_modulus_pa", "3.4e9");
  n.set("material.poisson_ratio", "0.35");
  n.set("material.friction", "0.09");
  n.set("material.restitution", "0.5");
  n.set("material.stiffness_level", "1e4");
  n.set("shear.inertial_number", "0.05");
  n.set("shear.normal_stress_pa", "129.4");
  n.set("run.strain", "0.005");
  n.set("run.sample_every_strain", "0.001");
  n.set("preparation.max_time_over_inertial", "20");
  return n;
}

TEST(SceneFuzz, EveryPerturbedSceneRunsOrFailsClearly) {
  std::mt19937_64 rng(20261213);
  int ran = 0, refused = 0, diverged = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Node scene = base_scene();
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const Field& f = fields()[rng() % fields().size()];
      if (rng() % 6 == 0) {
        scene.drop(f.path);
      } else {
        scene.set(f.path, f.values[rng() % f.values.size()]);
      }
    }
    const std::string json = scene.json();
    SCOPED_TRACE(json);
    try {
      const auto parsed = meniscus::scene::parse_scene_json(json, "fuzz");
      const auto plan = meniscus::scene::plan_run(parsed, 1);
      // Keep the run itself tiny whatever the edits asked for: the engine's stability is tested
      // elsewhere; here what matters is that a valid scene runs to a summary.
      auto small = parsed;
      small.mutable_grains()->set_count(std::min<std::uint32_t>(plan.engine.grains.count, 60));
      small.mutable_run()->set_strain(std::min(plan.strain, 0.005));
      small.mutable_run()->set_sample_every_strain(std::min(plan.sample_every_strain, 0.001));
      small.mutable_preparation()->set_max_time_over_inertial(5);
      const auto start = std::chrono::steady_clock::now();
      const auto result = meniscus::runner::run_scene(small, {});
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      EXPECT_EQ(result.summary.status(), "ok");
      EXPECT_LT(seconds, 60.0) << "a tiny run took too long";
      ++ran;
    } catch (const meniscus::InputError& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
      ++refused;
    } catch (const meniscus::NumericalError& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
      ++diverged;
    }
  }
  std::cout << "fuzzed scenes: " << ran << " ran, " << refused << " refused, " << diverged
            << " diverged with a message\n";
  EXPECT_GT(ran, 10);
  EXPECT_GT(refused, 50);
}

}  // namespace
