#pragma once
// The dashboard's files (the page, its script and style, and uPlot's), built into the program so
// that meniscusd serves them with nothing to install and no network (embed_assets.cmake writes
// the definition).
#include <span>
#include <string_view>

namespace meniscus::dashboard {

struct Asset {
  std::string_view path;  // as requested, e.g. "/app.js"
  std::string_view content_type;
  std::string_view body;
};

std::span<const Asset> assets();

}  // namespace meniscus::dashboard
