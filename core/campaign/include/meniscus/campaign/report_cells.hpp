#pragma once
// A campaign's done cells as `meniscus campaign report` reads them: each cell's grid values and
// measured state as a CampaignPoint, grouped into the curves of the seed paper's Fig. 6.
#include <google/protobuf/struct.pb.h>

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/campaign/cohesion_fit.hpp"
#include "meniscus/v1/campaign.pb.h"

namespace meniscus::campaign {

// The done cells that share every grid value but the inertial number: one curve of Fig. 6 (one
// P* at one liquid content; the dry cells form their own).
struct CellSeries {
  google::protobuf::Struct grid;           // the shared values, without inertial_number
  std::string label;                       // cell_label(grid): "P* = 2, liquid content = 0.03"
  bool dry = false;                        // P* = "dry"
  std::optional<double> reduced_pressure;  // the grid's, when it gives a number
  std::optional<double> liquid_content;
  std::vector<CampaignPoint> points;  // ascending I
};

struct ReportCells {
  std::vector<CampaignPoint> points;  // every done cell, in grid order
  std::vector<CellSeries> series;     // in the order of their first cell in the grid
  // Cells not in the report, by state: not done ("queued", "running", "failed", "cancelled"), or
  // "done" without mu_eff and phi.
  std::map<std::string, std::size_t> left_out;
  std::size_t left_out_count() const;
};

// A done cell's P* and liquid content are its grid values (absent when dry or when the grid has
// no such axis: the base scene's value is not in the status); its I is the measured one, else
// the grid's. Errors are kept only when every done cell has a positive one, because the fits
// take errors for all points or none.
ReportCells report_cells(const v1::CampaignStatus& status);

}  // namespace meniscus::campaign
