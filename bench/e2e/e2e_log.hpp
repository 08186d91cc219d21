#pragma once
// Reads the channels the end-to-end analysis needs from an LCM event log
// (LCM's own log API, lcm::LogFile). Event times are the logger's receive
// times. A message that does not decode is counted and skipped; a log cut
// short by a crash is read up to its last whole event.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "e2e_analysis.hpp"

namespace ssm::bench {

struct LogChannels {
  std::string scan_prefix = "SCAN_";
  std::string tracks = "TRACKS";
  std::string status = "SSM_STATUS";
  std::string command = "SSM_COMMAND";
};

struct LogReadResult {
  LogEvents events;
  std::int64_t events_read = 0;
  std::map<std::string, int> decode_errors;  // by channel
  std::int64_t first_us = 0, last_us = 0;    // event time span
};

// Throws std::runtime_error when the file cannot be opened as an LCM log.
LogReadResult read_log(const std::string& path, const LogChannels& channels);

// stall_probe.py output: "start_us end_us" per line, '#' comments. Throws
// std::runtime_error naming the file and line of a malformed line.
std::vector<Interval> read_stalls(const std::string& path);

}  // namespace ssm::bench
