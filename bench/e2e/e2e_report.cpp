#include "e2e_report.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include "ssm/common/json_writer.hpp"

namespace ssm::bench {

namespace {

std::string ms(std::int64_t us) {
  char b[32];
  std::snprintf(b, sizeof b, "%8.3f", static_cast<double>(us) / 1000.0);
  return b;
}
std::string ms(double us) {
  char b[32];
  std::snprintf(b, sizeof b, "%8.3f", us / 1000.0);
  return b;
}
std::string pct(double share) {
  char b[16];
  std::snprintf(b, sizeof b, "%5.1f%%", share * 100.0);
  return b;
}
std::string pad(std::string s, std::size_t w) {
  if (s.size() < w) s.append(w - s.size(), ' ');
  return s;
}

void row(std::ostream& out, const std::string& name, const Stats& s, const std::string& share) {
  out << "  " << pad(name, 34) << ms(s.p50_us) << ' ' << ms(s.p90_us) << ' ' << ms(s.p99_us) << ' ' << ms(s.max_us)
      << ' ' << ms(s.mean_us) << "  " << share << '\n';
}

void section(std::ostream& out, const std::string& title, const std::string& out_name,
             const std::vector<LatencySample>& samples, bool stall_probe) {
  const StageStats st = stage_stats(samples);
  out << title << " (n = " << samples.size() << ")\n";
  out << "  " << pad("stage [ms]", 34) << "     p50      p90      p99      max     mean   share\n";
  row(out, "total: scan utime -> " + out_name, st.total, pct(samples.empty() ? 0.0 : 1.0));
  row(out, "  driver:  scan utime -> SCAN", st.driver, pct(st.driver_share));
  row(out, "  tracker: SCAN -> TRACKS", st.tracker, pct(st.tracker_share));
  row(out, "  monitor: TRACKS -> " + out_name, st.monitor, pct(st.monitor_share));
  row(out, "  (tracker CPU per frame)", st.tracker_cpu, "");
  row(out, "  (monitor: TRACKS -> decision)", st.monitor_wait, "");
  row(out, "  (from the frame's oldest scan)", st.from_oldest, "");
  row(out, "(scan utime -> decision time)", st.to_decision, "");
  row(out, "(total, complete frames only)", st.total_complete, "");
  if (stall_probe) row(out, "(total, no machine stall)", st.total_no_stall, "");
  out << "  frames without every scanner (released by the wait): " << st.incomplete
      << "; TRACKS logged after the monitor had decided on it: " << st.logger_late << '\n';
}

void json_stats(common::JsonWriter& j, const Stats& s) {
  j.begin_object().key("n").value(s.n).key("p50_us").value(s.p50_us).key("p90_us").value(s.p90_us);
  j.key("p99_us").value(s.p99_us).key("max_us").value(s.max_us).key("min_us").value(s.min_us);
  j.key("mean_us").fixed(s.mean_us, 1).end_object();
}

void json_section(common::JsonWriter& j, const std::vector<LatencySample>& samples, std::int64_t target_us) {
  const StageStats st = stage_stats(samples);
  j.begin_object().key("n").value(std::uint64_t{samples.size()}).key("stages").begin_object();
  const std::pair<const char*, const Stats*> stages[] = {{"total", &st.total},
                                                         {"driver", &st.driver},
                                                         {"tracker", &st.tracker},
                                                         {"monitor", &st.monitor},
                                                         {"tracker_cpu", &st.tracker_cpu},
                                                         {"monitor_wait", &st.monitor_wait},
                                                         {"from_oldest_scan", &st.from_oldest},
                                                         {"to_decision", &st.to_decision},
                                                         {"total_complete_frames", &st.total_complete},
                                                         {"total_no_stall", &st.total_no_stall}};
  for (const auto& [name, s] : stages) {
    j.key(name);
    json_stats(j, *s);
  }
  j.end_object();
  j.key("share").begin_object().key("driver").fixed(st.driver_share, 4);
  j.key("tracker").fixed(st.tracker_share, 4).key("monitor").fixed(st.monitor_share, 4).end_object();
  j.key("incomplete").value(st.incomplete).key("stalled").value(st.stalled).key("logger_late").value(st.logger_late);
  j.key("p99_meets_target");
  if (samples.empty())
    j.null();
  else
    j.value(st.total.p99_us <= target_us);
  j.end_object();
}

}  // namespace

void write_table(std::ostream& out, const ReportInfo& info, const Analysis& a) {
  const Counts& c = a.counts;
  int occ = 0;
  for (const auto& x : a.commands) occ += x.trigger == "occlusion";
  char b[64];
  std::snprintf(b, sizeof b, "%.1f", info.duration_s);
  out << "End-to-end latency: scan utime -> published output, stages by the log's event times\n";
  out << "log: " << info.log_path << " (" << b << " s, " << info.events << " events, " << info.decode_errors
      << " undecodable)\n";
  out << "monitor commands: " << c.commands << " (others' ignored: " << c.other_senders << "), changes: " << c.changes
      << " (caused by a scan: " << c.from_scan << ", " << occ
      << " of them via OCCLUSION; robot input or timer: " << c.not_from_scan << "; without a status: " << c.no_status
      << "; frame or scan not in the log: " << c.unmatched << ")\n";
  std::snprintf(b, sizeof b, "%.1f", info.warmup_s);
  out << "TRACKS frames: " << c.frames << ", measured: " << c.frames_decided << "; warm-up (first " << b
      << " s after the first frame with all " << c.scanners << " scanners) not measured: " << c.warmup_decisions
      << " frames, " << c.warmup_commands << " command changes\n\n";
  if (info.stall_probe) {
    std::snprintf(b, sizeof b, "%.1f", static_cast<double>(info.stall_max_us) / 1000.0);
    out << "machine stalls (stall_probe.py, a SCHED_FIFO 1 ms sleeper per CPU): " << info.stalls << ", longest " << b
        << " ms\n\n";
  }
  section(out, "SSM_COMMAND changes caused by a scan", "SSM_COMMAND", a.commands, info.stall_probe);
  out << '\n';
  section(out, "Every frame's first decision (SSM_STATUS)", "SSM_STATUS", a.decisions, info.stall_probe);
  const StageStats cs = stage_stats(a.commands), ds = stage_stats(a.decisions);
  out << "\ntarget p99 <= " << ms(info.target_p99_us) << " ms: commands "
      << (a.commands.empty() ? "no samples" : (cs.total.p99_us <= info.target_p99_us ? "met" : "NOT met"))
      << ", decisions "
      << (a.decisions.empty() ? "no samples" : (ds.total.p99_us <= info.target_p99_us ? "met" : "NOT met")) << '\n';
}

void write_json(std::ostream& out, const ReportInfo& info, const Analysis& a) {
  const Counts& c = a.counts;
  // Compact: the header, the counts and each section on a line of its own.
  common::JsonWriter j(common::JsonWriter::Layout::kInline);
  j.begin_object().key("log").value(info.log_path).key("duration_s").fixed(info.duration_s, 3);
  j.key("events").value(info.events).key("decode_errors").value(info.decode_errors);
  j.key("target_p99_us").value(info.target_p99_us);
  j.line_break().key("counts").begin_object();
  j.key("commands").value(c.commands).key("other_senders").value(c.other_senders).key("changes").value(c.changes);
  j.key("from_scan").value(c.from_scan).key("not_from_scan").value(c.not_from_scan);
  j.key("no_status").value(c.no_status).key("unmatched").value(c.unmatched).key("frames").value(c.frames);
  j.key("frames_decided").value(c.frames_decided).key("scanners").value(c.scanners);
  j.key("warmup_s").value(info.warmup_s).key("warmup_decisions").value(c.warmup_decisions);
  j.key("warmup_commands").value(c.warmup_commands).key("stalls");
  if (info.stall_probe)
    j.value(info.stalls);
  else
    j.null();
  j.key("stall_max_us").value(info.stall_max_us).end_object();
  j.line_break().key("commands");
  json_section(j, a.commands, info.target_p99_us);
  j.line_break().key("decisions");
  json_section(j, a.decisions, info.target_p99_us);
  j.end_object();
  out << j.str() << '\n';
}

void write_csv(std::ostream& out, const Analysis& a) {
  out << "kind,trigger,op,scanner_id,frame_utime,total_us,driver_us,tracker_us,monitor_us,from_oldest_us,"
         "tracker_cpu_us,monitor_wait_us,to_decision_us,nscans,stalled\n";
  auto lines = [&](const char* kind, const std::vector<LatencySample>& v) {
    for (const auto& x : v)
      out << kind << ',' << x.trigger << ',' << static_cast<int>(x.op) << ',' << x.scanner_id << ',' << x.frame_utime
          << ',' << x.total_us << ',' << x.driver_us << ',' << x.tracker_us << ',' << x.monitor_us << ','
          << x.from_oldest_us << ',' << x.tracker_cpu_us << ',' << x.monitor_wait_us << ',' << x.to_decision_us << ','
          << x.nscans << ',' << (x.stalled ? 1 : 0) << '\n';
  };
  lines("command", a.commands);
  lines("decision", a.decisions);
}

}  // namespace ssm::bench
