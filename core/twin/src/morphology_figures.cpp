#include "meniscus/twin/morphology_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace meniscus::twin {
namespace {

// The smallest liquid content of each group, ascending.
std::vector<double> group_keys(std::vector<double> contents, double relative_tolerance) {
  std::sort(contents.begin(), contents.end());
  std::vector<double> keys;
  for (const double c : contents) {
    if (keys.empty() || std::abs(c - keys.back()) > relative_tolerance * keys.back()) {
      keys.push_back(c);
    }
  }
  return keys;
}

bool in_group(double content, double key, double relative_tolerance) {
  return std::abs(content - key) <= relative_tolerance * key;
}

// The series named `label`, made on first use; the figure keeps them in first-use order.
FigureSeries& series_named(FigureData& figure, const std::string& label, bool line) {
  for (auto& s : figure.series)
    if (s.label == label) return s;
  FigureSeries& made = figure.series.emplace_back();
  made.label = label;
  made.line = line;
  return made;
}

}  // namespace

double liquid_content_of(const v1::TomographyMorphology& t) {
  return t.has_liquid_content() ? t.liquid_content() : t.measured_liquid_content();
}

std::vector<FigureData> morphology_figures(std::span<const v1::TomographyMorphology> tomographies,
                                           std::span<const SimulatedMorphologyRun> simulations,
                                           double liquid_content_rel) {
  std::vector<double> contents;
  for (const auto& t : tomographies)
    if (t.has_strain()) contents.push_back(liquid_content_of(t));
  for (const auto& s : simulations) contents.push_back(s.liquid_content);

  std::vector<FigureData> figures;
  for (const double key : group_keys(contents, liquid_content_rel)) {
    FigureData& figure = figures.emplace_back();
    figure.name = fmt::format("morphology_eps{:g}", key);
    figure.title = fmt::format(
        "Liquid morphology at liquid content {:g}: tomography (points), simulation (lines)", key);
    figure.x_label = "shear strain";
    figure.y_label = "frequency of the morphology";
    // Points sorted by strain, so that a reader of the CSV sees each class's evolution.
    std::vector<const v1::TomographyMorphology*> volumes;
    for (const auto& t : tomographies) {
      if (t.has_strain() && in_group(liquid_content_of(t), key, liquid_content_rel))
        volumes.push_back(&t);
    }
    std::stable_sort(volumes.begin(), volumes.end(),
                     [](const auto* a, const auto* b) { return a->strain() < b->strain(); });
    for (const auto* t : volumes) {
      for (const auto& c : t->classes()) {
        if (c.count() <= 0) continue;
        FigureSeries& s = series_named(figure, c.name() + " (tomography)", false);
        s.x.push_back(t->strain());
        s.y.push_back(c.frequency());
        s.y_err.push_back(0);
      }
    }
    for (const auto& run : simulations) {
      if (!in_group(run.liquid_content, key, liquid_content_rel)) continue;
      for (const auto& c : run.morphology.classes()) {
        if (c.count() <= 0) continue;
        FigureSeries& s = series_named(figure, c.name() + " (" + run.label + ")", true);
        for (const double strain : {run.from_strain, run.to_strain}) {
          s.x.push_back(strain);
          s.y.push_back(c.frequency());
          s.y_err.push_back(0);
        }
      }
    }
  }
  return figures;
}

}  // namespace meniscus::twin
