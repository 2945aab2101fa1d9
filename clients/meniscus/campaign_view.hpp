#pragma once
// How the campaign commands show a grid: its axes in the order the grid varies them, a cell's
// value of each, and campaign status as a table or as JSON (each cell with its grid values at
// its top level too, in axis order).
#include <google/protobuf/struct.pb.h>

#include <string>
#include <vector>

#include "meniscus/v1/campaign.pb.h"

namespace meniscus::cli {

// "0.01", "dry", or "-" when the cell has no value on that axis.
std::string axis_value_text(const google::protobuf::Struct& grid, const std::string& axis);

// "123.4 CPU s (0.0343 CPU h)"
std::string cpu_time_text(double cpu_s);

void print_quote_table(const v1::CampaignQuote& quote);
void print_status_table(const v1::CampaignStatus& status);
// One line: "campaign 3 'name': 5/8 done, 1 running, 2 queued; 62 % of the quoted CPU, ETA 40 s"
std::string status_line(const v1::CampaignStatus& status);

// Protobuf JSON of the message with every Struct of a grid written in axis order.
std::string quote_json(const v1::CampaignQuote& quote);
// Each cell also carries its grid values at its top level ("inertial_number": 0.01).
std::string status_json(const v1::CampaignStatus& status);

}  // namespace meniscus::cli
