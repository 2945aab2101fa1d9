#include "meniscus/acquisition/parse.hpp"

#include <istream>
#include <iterator>

#include "pipeline.hpp"

namespace meniscus::acquisition {

Export parse_export(std::string_view bytes, const std::string& source,
                    const ParseOptions& options) {
  Pipeline pipeline(source, options, /*retain_points=*/true);
  pipeline.feed(bytes);
  pipeline.finish();
  return std::move(pipeline.assembler().document());
}

Export parse_export(std::istream& in, const std::string& source, const ParseOptions& options) {
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parse_export(bytes, source, options);
}

}  // namespace meniscus::acquisition
