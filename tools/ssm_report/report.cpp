#include "report.hpp"

#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <fstream>

#include "plot.hpp"
#include "ssm/common/json_writer.hpp"

namespace ssm::tools {
namespace {

using common::Json;
using common::JsonLayout;

// Colours (BGR) shared by every plot.
const cv::Scalar kSpeed(180, 90, 20), kDist(40, 40, 40), kPause(0, 140, 255), kContact(0, 0, 220),
    kStop(160, 0, 160), kEvent(235, 245, 235), kFailed(215, 215, 255);

std::optional<double> rel_s(const Report& r, std::optional<core::TimeUs> t) {
  if (!t) return std::nullopt;
  return core::us_to_s(*t - r.inputs.log_start_us);
}

}  // namespace

Report make_report(LogInputs inputs, const ReportOptions& opt) {
  Report r;
  r.inputs = std::move(inputs);
  r.events = core::find_approach_events(r.inputs.truth, r.inputs.thresholds, r.inputs.commands, opt.events);
  r.summary = core::summarize_trial(r.inputs.truth, r.inputs.commands, r.events, opt.full_speed_m_s,
                                    opt.full_speed_tolerance, opt.events.stopped_speed_m_s);
  return r;
}

std::string report_to_json(const Report& r, const std::string& log_name) {
  Json events = Json::array();
  for (const core::ApproachEvent& e : r.events) {
    events.push_back({{"t_start_s", rel_s(r, e.start_us)},
                      {"t_end_s", rel_s(r, e.end_us)},
                      {"open_at_end", e.open_at_end},
                      {"min_distance_m", e.min_distance_m},
                      {"t_min_distance_s", rel_s(r, e.min_distance_us)},
                      {"contact_threshold_m", e.contact_threshold_m},
                      {"stopped_before_contact", e.stopped_before_contact},
                      {"approach_threshold_m", e.approach_threshold_m},
                      {"pause_threshold_m", e.pause_threshold_m},
                      {"stop_issued_s", rel_s(r, e.stop_issued_us)},
                      {"stopping_time_s", e.stopping_time_s},
                      {"stopping_distance_m", e.stopping_distance_m},
                      {"contact_threshold_crossed_s", rel_s(r, e.contact_threshold_crossed_us)},
                      {"speed_at_contact_threshold_m_s", e.speed_at_contact_threshold_m_s},
                      {"max_speed_below_contact_m_s", e.max_speed_below_contact_m_s},
                      {"time_below_contact_s", e.time_below_contact_s},
                      {"contact_flagged", e.contact_flagged}});
  }
  const core::TrialSummary& s = r.summary;
  std::int64_t errors = 0, rejected = 0;
  for (const auto& [ch, n] : r.inputs.decode_errors) errors += n;
  for (const auto& [ch, n] : r.inputs.rejected) rejected += n;
  const Json summary = {{"events", s.events},
                        {"failures", s.failures},
                        {"robot_travel_m", s.robot_travel_m},
                        {"time_at_full_speed_s", s.time_at_full_speed_s},
                        {"full_speed_m_s", s.full_speed_m_s},
                        {"time_at_rest_s", s.time_at_rest_s},
                        {"duration_s", s.duration_s},
                        {"min_distance_m", s.min_distance_m},
                        {"contacts", s.contacts},
                        {"stops_issued", s.stops_issued},
                        {"truth_samples", r.inputs.truth.size()},
                        {"status_samples", r.inputs.thresholds.size()},
                        {"command_samples", r.inputs.commands.size()},
                        {"log_events", r.inputs.events_read},
                        {"decode_errors", errors},
                        {"rejected_messages", rejected}};
  const Json j = {{"log", log_name}, {"events", std::move(events)}, {"summary", summary}};
  return json_text(j, JsonLayout::kIndented) + "\n";
}

namespace {

PlotSpec make_spec(const Report& r, double x0, double x1, const std::string& title,
                   const std::vector<const core::ApproachEvent*>& shown) {
  PlotSpec spec;
  spec.title = title;
  spec.x_min = x0;
  spec.x_max = x1;
  PlotSeries speed{"TCP speed", kSpeed, {}, false, false, 2};
  PlotSeries dist{"TCP-human distance", kDist, {}, false, false, 2};
  PlotSeries contact{"contact threshold C", kContact, {}, true, true, 2};
  for (const auto& t : r.inputs.truth) {
    const double x = core::us_to_s(t.utime - r.inputs.log_start_us);
    if (x < x0 - 1.0 || x > x1 + 1.0) continue;
    speed.points.push_back({x, t.tcp_speed_m_s});
    dist.points.push_back({x, t.distance_m.value_or(NAN)});
    contact.points.push_back({x, t.contact_threshold_m});
  }
  PlotSeries pause{"pause threshold S", kPause, {}, true, false, 2};
  for (const auto& s : r.inputs.thresholds) {
    const double x = core::us_to_s(s.utime - r.inputs.log_start_us);
    if (x < x0 - 1.0 || x > x1 + 1.0) continue;
    pause.points.push_back({x, s.pause_threshold_m.value_or(NAN)});
  }
  if (!pause.points.empty()) pause.points.push_back({x1 + 1.0, pause.points.back().y});

  PlotPanel top{"TCP speed [m/s]", {speed}, {}, {}, 0.0, std::nullopt};
  PlotPanel bottom{"distance [m]", {dist, pause, contact}, {}, {}, 0.0, std::nullopt};
  for (const core::ApproachEvent* e : shown) {
    const double a = core::us_to_s(e->start_us - r.inputs.log_start_us);
    const double b = core::us_to_s(e->end_us - r.inputs.log_start_us);
    const PlotSpan span{a, b, e->stopped_before_contact ? kEvent : kFailed,
                        e->stopped_before_contact ? "approach event" : "FAILED event"};
    top.spans.push_back(span);
    bottom.spans.push_back(span);
    if (e->stop_issued_us) {
      const PlotMarker m{core::us_to_s(*e->stop_issued_us - r.inputs.log_start_us), kStop, "stop issued"};
      top.markers.push_back(m);
      bottom.markers.push_back(m);
    }
  }
  // Cap the distance axis so that far-away humans do not flatten the approach.
  double dmax = 0.0;
  for (const auto& p : pause.points) if (std::isfinite(p.y) && p.x >= x0 && p.x <= x1) dmax = std::max(dmax, p.y);
  for (const auto& p : contact.points) dmax = std::max(dmax, p.y);
  bottom.y_max = std::max(3.0, 1.6 * dmax);
  spec.panels = {top, bottom};
  return spec;
}

std::string verdict(const core::ApproachEvent& e) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s, min distance %.2f m", e.stopped_before_contact ? "PASS" : "FAIL",
                e.min_distance_m);
  return buf;
}

}  // namespace

std::vector<std::string> write_plots(const Report& r, const ReportOptions& opt,
                                     const std::filesystem::path& dir) {
  std::vector<std::string> files;
  if (r.inputs.truth.empty()) return files;
  const double t0 = core::us_to_s(r.inputs.truth.front().utime - r.inputs.log_start_us);
  const double t1 = core::us_to_s(r.inputs.truth.back().utime - r.inputs.log_start_us);
  std::vector<const core::ApproachEvent*> all;
  for (const auto& e : r.events) all.push_back(&e);
  char title[200];
  std::snprintf(title, sizeof title, "Trial: %d approach events, %d failed, robot travel %.1f m",
                r.summary.events, r.summary.failures, r.summary.robot_travel_m);
  auto write = [&](const PlotSpec& spec, const std::string& name) {
    const std::filesystem::path p = dir / name;
    if (!cv::imwrite(p.string(), render_plot(spec))) throw std::runtime_error("cannot write " + p.string());
    files.push_back(name);
  };
  write(make_spec(r, t0, t1, title, all), "trial.png");
  for (std::size_t k = 0; k < r.events.size(); ++k) {
    const auto& e = r.events[k];
    const double a = core::us_to_s(e.start_us - r.inputs.log_start_us) - opt.event_plot_margin_s;
    const double b = core::us_to_s(e.end_us - r.inputs.log_start_us) + opt.event_plot_margin_s;
    std::snprintf(title, sizeof title, "Event %zu: %s", k + 1, verdict(e).c_str());
    write(make_spec(r, std::max(a, t0), std::min(b, t1), title, {&e}), "event_" + std::to_string(k + 1) + ".png");
  }
  return files;
}

int run_report(const std::filesystem::path& log, const std::filesystem::path& out_dir,
               const ReportOptions& opt) {
  LogInputs in;
  try {
    in = read_log_inputs(log, opt.channels);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kExitError;
  }
  for (const auto& [ch, n] : in.decode_errors) spdlog::warn("{}: {} events on {} could not be decoded (skipped)", log.string(), n, ch);
  for (const auto& [ch, n] : in.rejected) spdlog::warn("{}: {} messages on {} were unusable (skipped)", log.string(), n, ch);
  if (in.truth.empty()) {
    spdlog::error("{}: no usable {} messages: nothing to measure", log.string(), opt.channels.truth);
    return kExitError;
  }
  const Report r = make_report(std::move(in), opt);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    spdlog::error("cannot create {}: {}", out_dir.string(), ec.message());
    return kExitError;
  }
  {
    std::ofstream f(out_dir / "report.json");
    f << report_to_json(r, log.filename().string());
    if (!f) {
      spdlog::error("cannot write {}", (out_dir / "report.json").string());
      return kExitError;
    }
  }
  if (opt.plots) {
    try {
      write_plots(r, opt, out_dir);
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      return kExitError;
    }
  }
  for (std::size_t k = 0; k < r.events.size(); ++k) {
    const auto& e = r.events[k];
    spdlog::info("event {}: t {:.2f} s, min distance {:.3f} m, {}", k + 1,
                 core::us_to_s(e.start_us - r.inputs.log_start_us), e.min_distance_m,
                 e.stopped_before_contact ? "stopped before contact" : "FAILED: moving inside the contact threshold");
  }
  spdlog::info("{} events, {} failures, robot travel {:.2f} m, {:.1f} s at full speed; wrote {}",
               r.summary.events, r.summary.failures, r.summary.robot_travel_m, r.summary.time_at_full_speed_s,
               (out_dir / "report.json").string());
  return r.summary.failures > 0 ? kExitFailure : kExitPass;
}

}  // namespace ssm::tools
