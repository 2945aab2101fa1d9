#pragma once
// `meniscus campaign status ID [--json] [--wait]`, `campaign list`, `campaign cancel ID`.
#include <CLI/CLI.hpp>

#include "subcommands.hpp"

namespace meniscus::cli {

void add_campaign_queries(CLI::App& campaign_group, Context& context);

}  // namespace meniscus::cli
