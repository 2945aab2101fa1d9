# Campaigns: a grid of states around one scene (the seed paper's Fig. 6, 8 and 9). Reading the
# campaign file, expanding it into full scenes, their reuse keys, the quote of the whole grid and
# its cheapest-first order, the Eq. 9 fit of its points and the numbers of its report (the twin's
# figure data). Pure library: no storage, no bus. libsodium hashes the reuse keys.
meniscus_add_library(meniscus_campaign STATIC ALIAS meniscus::campaign INCLUDE include
  SOURCES src/json_message.cpp src/campaign_file.cpp src/grid.cpp src/scene_field.cpp
          src/scene_key.cpp src/campaign_quote.cpp src/cell_state.cpp src/cohesion_fit.cpp
          src/campaign_status.cpp src/report_cells.cpp src/cohesion_table.cpp
          src/campaign_figures.cpp src/campaign_report.cpp
  PUBLIC meniscus::proto meniscus::rheology meniscus::common meniscus::twin
  PRIVATE meniscus::scene meniscus::accuracy meniscus::experiment
          PkgConfig::SODIUM)
