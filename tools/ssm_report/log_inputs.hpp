#pragma once
// Reads what the report needs from an LCM log: ground truth, the monitor's
// pause thresholds and its commands. Undecodable events are counted and skipped.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ssm/core/evaluation/approach_events.hpp"

namespace ssm::tools {

struct ReportChannels {
  std::string truth = "GROUND_TRUTH";
  std::string status = "SSM_STATUS";
  std::string command = "SSM_COMMAND";
};

struct LogInputs {
  std::vector<core::TruthSample> truth;
  std::vector<core::ThresholdSample> thresholds;
  std::vector<core::CommandSample> commands;
  core::TimeUs log_start_us = 0;   // timestamp of the log's first event
  core::TimeUs log_end_us = 0;
  std::int64_t events_read = 0;
  std::map<std::string, std::int64_t> decode_errors;   // by channel
  std::map<std::string, std::int64_t> rejected;        // decoded but unusable, by channel
};

// Throws std::runtime_error when the file cannot be opened.
LogInputs read_log_inputs(const std::filesystem::path& log, const ReportChannels& channels);

}  // namespace ssm::tools
