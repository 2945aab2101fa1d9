#pragma once
// The one rule that names a liquid body (a cluster of the simulation's bridges, or a connected body
// of liquid in a tomography volume) by the grains it wets and the bridges (wetted grain-grain
// contacts) it holds. The simulation and the tomography both class through this file, so that
// their figures can be put side by side.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace meniscus::morphology {

// Names count bridges, as Scheel et al. (2008) and the seed paper do: a trimer holds 3, a
// pentamer 5. An "open" class is a tree one bridge short of the ring of its grains.
enum class MorphologyClass {
  bridge,         // 2 grains, 1 bridge: the binary bridge of the pendular model (the paper's dimer)
  open_trimer,    // 3 grains, 2 bridges: a chain merged on its middle grain
  trimer,         // 3 grains, 3 bridges: a triangle of bridges around a filled pore
  open_tetramer,  // 4 grains, 3 bridges: a chain or a star
  tetramer,       // 4 grains, 4 bridges: a ring of four, or a triangle with a tail
  pentamer,       // 4 grains, 5 bridges: two triangles sharing a bridge
  larger,         // more than 4 grains, or 4 grains with all 6 pairs bridged
  irregular,      // wets more grains than its bridges connect (bridges < grains - 1): tomography
                  // only, liquid touching a grain away from its bridges
};

inline constexpr std::array kMorphologyClasses = {
    MorphologyClass::bridge,        MorphologyClass::open_trimer, MorphologyClass::trimer,
    MorphologyClass::open_tetramer, MorphologyClass::tetramer,    MorphologyClass::pentamer,
    MorphologyClass::larger,        MorphologyClass::irregular};

// The public name (JSON, text, docs): "bridge", "open_trimer", ...
std::string_view name(MorphologyClass morphology);

// The class of a body that wets `grains` grains and holds `bridges` bridges; nullopt for a body
// that holds no bridge or wets fewer than two grains (a drop on one grain, a stray speck), which
// is no morphology of the pendular state.
std::optional<MorphologyClass> classify(std::size_t grains, std::size_t bridges);

// The grains and bridges that define a class; nullopt for `larger` and `irregular`, which span
// many.
struct ClassShape {
  std::size_t grains;
  std::size_t bridges;
};
std::optional<ClassShape> shape_of(MorphologyClass morphology);

}  // namespace meniscus::morphology
