#include "log_inputs.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <stdexcept>

#include "lcm_convert.hpp"
#include "ssm/common/lcm_decode.hpp"

namespace ssm::tools {
namespace {

template <class Msg>
bool decode(const lcm::LogEvent& ev, Msg& m) {
  return common::decode_lcm(m, ev.data, static_cast<std::size_t>(ev.datalen));
}

template <class T>
void sort_by_time(std::vector<T>& v) {
  std::stable_sort(v.begin(), v.end(), [](const T& a, const T& b) { return a.utime < b.utime; });
}

}  // namespace

LogInputs read_log_inputs(const std::filesystem::path& log, const ReportChannels& ch) {
  if (!std::filesystem::is_regular_file(log))
    throw std::runtime_error("cannot read log " + log.string() + ": no such file");
  lcm::LogFile file(log.string(), "r");
  if (!file.good()) throw std::runtime_error("cannot open log " + log.string());
  LogInputs in;
  bool first = true;
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    ++in.events_read;
    if (first) in.log_start_us = ev->timestamp, first = false;
    in.log_end_us = std::max(in.log_end_us, ev->timestamp);
    if (ev->channel == ch.truth) {
      ssm::ground_truth_t m;
      if (!decode(*ev, m)) { ++in.decode_errors[ev->channel]; continue; }
      if (auto s = to_truth_sample(m)) in.truth.push_back(*s);
      else ++in.rejected[ev->channel];
    } else if (ev->channel == ch.status) {
      ssm::ssm_status_t m;
      if (!decode(*ev, m)) { ++in.decode_errors[ev->channel]; continue; }
      in.thresholds.push_back(to_threshold_sample(m));
    } else if (ev->channel == ch.command) {
      ssm::ssm_command_t m;
      if (!decode(*ev, m)) { ++in.decode_errors[ev->channel]; continue; }
      if (auto c = to_command_sample(m)) in.commands.push_back(*c);
      else ++in.rejected[ev->channel];
    }
  }
  // Messages carry measurement times; logging order may differ slightly.
  sort_by_time(in.truth);
  sort_by_time(in.thresholds);
  sort_by_time(in.commands);
  return in;
}

}  // namespace ssm::tools
