#pragma once
// Rheometer points turned into complete annular-cell readings (physics.md section 6): the SI
// values of the channels the conversions need, a derivable channel derived (rotation speed from
// the deflection angle, the angle from the speed, the gap from the header). Works point by point,
// so that a followed file and a whole file give the same readings.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/acquisition/model.hpp"
#include "meniscus/rheology/rheometer_reading.hpp"

namespace meniscus::experiment {

struct AnnularPoint {
  std::size_t block = 0;
  std::size_t line = 0;
  double time_s = 0;
  double torque_nm = 0;
  double normal_force_n = 0;
  double gap_m = 0;
  double rotation_rad_s = 0;
  double deflection_angle_rad = 0;
  std::optional<double> temperature_k;
  std::string status;
  bool marked_invalid = false;
  std::vector<double> original;  // the point's values in the file's units, one per column
};

rheology::RheometerReading to_reading(const AnnularPoint& point);

class AnnularPointBuilder {
 public:
  // Throws InputError naming the block and every required channel that is missing and cannot
  // be derived.
  AnnularPointBuilder(const acquisition::Block& block, std::size_t block_index,
                      const std::string& source);

  // The reading of `point`, or nullopt with `why` when a required value is missing (NaN or
  // empty cell): such a point is counted and skipped.
  std::optional<AnnularPoint> next(const acquisition::Point& point, std::string& why);

 private:
  double value(const acquisition::Point& point, std::optional<std::size_t> column) const;

  std::vector<acquisition::Column> columns_;
  std::size_t block_index_;
  std::optional<double> header_gap_m_;
  std::optional<std::size_t> time_, torque_, force_, gap_, speed_, angle_, temperature_;
  std::optional<double> previous_time_s_, previous_angle_rad_, previous_speed_rad_s_;
  double integrated_angle_rad_ = 0;
};

}  // namespace meniscus::experiment
