#include "job_messages.hpp"

#include "meniscus/runner/series.hpp"

namespace meniscus::daemon {

v1::JobProgress job_progress(std::uint64_t job_id, const runner::Progress& progress) {
  v1::JobProgress body;
  body.set_job_id(job_id);
  body.set_phase(progress.phase);
  body.set_step(progress.step);
  body.set_steps_per_s(progress.steps_per_s);
  body.set_eta_s(progress.eta_s);
  const double target = progress.target_strain;
  body.set_progress_fraction(target > 0 ? progress.strain / target : 0.0);
  body.set_strain(progress.strain);
  body.set_target_strain(target);
  body.set_mu_eff(progress.mu_eff);
  body.set_solid_fraction(progress.solid_fraction);
  body.set_normal_stress_pa(progress.normal_stress_pa);
  return body;
}

std::vector<v1::SeriesPoint> series_points(const std::vector<runner::SeriesRow>& rows) {
  std::vector<v1::SeriesPoint> points;
  points.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    points.push_back(runner::to_series_point(rows[i], static_cast<std::uint32_t>(i)));
  return points;
}

}  // namespace meniscus::daemon
