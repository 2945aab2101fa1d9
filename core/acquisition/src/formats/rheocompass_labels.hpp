#pragma once
// RheoCompass structural labels in each export language (folded as text::fold writes them).
#include <string_view>

namespace meniscus::acquisition::rheocompass {

enum class Section { none, project, test, result, interval_points, interval_data };

struct SectionLabel {
  std::string_view folded;
  Section section;
  std::string_view language;  // empty when the label is the same in several languages
};

inline constexpr SectionLabel section_labels[] = {
    {"project", Section::project, "en"},
    {"projet", Section::project, "fr"},
    {"projekt", Section::project, "de"},
    {"projeto", Section::project, "pt"},
    {"test", Section::test, ""},
    {"teste", Section::test, "pt"},
    {"result", Section::result, "en"},
    {"resultat", Section::result, "fr"},
    {"ergebnis", Section::result, "de"},
    {"resultado", Section::result, "pt"},
    {"interval and data points", Section::interval_points, "en"},
    {"intervalle et points de donnees", Section::interval_points, "fr"},
    {"intervall und datenpunkte", Section::interval_points, "de"},
    {"intervalo e ponto de dados", Section::interval_points, "pt"},
    {"intervalo e pontos de dados", Section::interval_points, "pt"},
    {"interval data", Section::interval_data, "en"},
    {"interval donnees", Section::interval_data, "fr"},
    {"intervalle donnees", Section::interval_data, "fr"},
    {"donnees d'intervalle", Section::interval_data, "fr"},
    {"intervalldaten", Section::interval_data, "de"},
    {"dados do intervalo", Section::interval_data, "pt"},
};

inline const SectionLabel* find_section(std::string_view folded_first_cell) {
  for (const auto& label : section_labels) {
    if (label.folded == folded_first_cell) return &label;
  }
  return nullptr;
}

}  // namespace meniscus::acquisition::rheocompass
