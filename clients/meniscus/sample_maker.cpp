#include "sample_maker.hpp"

#include <iostream>

namespace meniscus::cli {

std::optional<v1::RunSample> SampleMaker::make(const acquisition::Block& block,
                                               std::size_t block_index,
                                               const acquisition::Point& point) {
  auto builder = builders_.find(block_index);
  if (builder == builders_.end()) {
    builder =
        builders_.emplace(block_index, experiment::AnnularPointBuilder(block, block_index, source_))
            .first;
    blocks_[static_cast<std::uint32_t>(block_index)] = describe(block, block_index);
  }
  std::string why;
  const auto reading = builder->second.next(point, why);
  if (!reading) {
    std::cerr << "meniscus acquire: " << source_ << ":" << point.line << ": point skipped: " << why
              << "\n";
    ++skipped_;
    return std::nullopt;
  }
  v1::RunSample sample;
  sample.set_seq(++seq_);
  sample.set_block(static_cast<std::uint32_t>(block_index));
  sample.set_source_line(static_cast<std::uint32_t>(reading->line));
  sample.set_time_s(reading->time_s);
  sample.set_torque_nm(reading->torque_nm);
  sample.set_normal_force_n(reading->normal_force_n);
  sample.set_gap_m(reading->gap_m);
  sample.set_rotation_rad_s(reading->rotation_rad_s);
  sample.set_deflection_angle_rad(reading->deflection_angle_rad);
  if (reading->temperature_k) sample.set_temperature_k(*reading->temperature_k);
  sample.set_status(reading->status);
  sample.set_marked_invalid(reading->marked_invalid);
  for (const double v : reading->original) sample.add_original(v);
  return sample;
}

v1::RunBlock SampleMaker::describe(const acquisition::Block& block, std::size_t index) {
  v1::RunBlock out;
  out.set_index(static_cast<std::uint32_t>(index));
  out.set_name(block.name);
  out.set_test(block.test);
  out.set_source_line(static_cast<std::uint32_t>(block.line));
  for (const auto& column : block.columns) {
    auto* c = out.add_columns();
    c->set_label(column.label);
    c->set_unit(column.unit);
    c->set_channel(std::string(acquisition::to_string(column.channel)));
    c->set_si_unit(column.si_unit);
  }
  return out;
}

}  // namespace meniscus::cli
