#pragma once
// What ssm_logtool does, as functions: info, dump (JSON lines), cut, digest.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "ssm/logger/lcm_schema.hpp"
#include "ssm/logger/channel_filter.hpp"
#include "ssm/logger/log_reader.hpp"

namespace ssm::logger {

struct ChannelInfo {
  std::string name;
  uint64_t count = 0;
  uint64_t bytes = 0;                       // payload bytes
  std::map<std::string, uint64_t> types;    // type name (or "unknown 0x...") -> count
  double rate_hz = 0.0;                     // (count - 1) / (last - first)
  int64_t first_utime = 0, last_utime = 0;
};

struct LogInfo {
  std::string path;
  uint64_t events = 0, file_bytes = 0, truncated_tail_bytes = 0;
  int64_t start_utime = 0, end_utime = 0;
  double duration_s = 0.0;
  bool monotonic = true;
  std::vector<ChannelInfo> channels;  // sorted by name
};

LogInfo log_info(const LogReader& reader, const logger::lcm_schema::Registry& types);
void print_info(std::ostream& out, const LogInfo& info);

// One JSON object (no newline):
//   {"channel":C,"utime":T,"type":"ssm.x_t","msg":{...}}
// and for a payload whose fingerprint no known type has:
//   {"channel":C,"utime":T,"type":null,"size":N,"fingerprint":"0x..."}
// A known fingerprint whose payload does not decode gives the second form
// with the "type" and an "error" member. `ok` is set false in both cases.
std::string dump_event_json(const logger::lcm_schema::Registry& types, const EventView& ev, bool* ok = nullptr);

struct DumpStats {
  uint64_t events = 0, unknown = 0, errors = 0;
};
DumpStats dump_log(std::ostream& out, const LogReader& reader, const logger::lcm_schema::Registry& types,
                   const ChannelFilter& filter, double start_s = 0.0,
                   double end_s = std::numeric_limits<double>::infinity());

// Writes the events in [start_s, end_s] (from the log's start) that the
// filter accepts to a new log (refuses an existing one). Returns the count.
uint64_t cut_log(const LogReader& reader, double start_s, double end_s, const std::filesystem::path& out,
                 const ChannelFilter& filter = ChannelFilter());

// FNV-1a 64 of a payload: to compare logs event by event.
uint64_t payload_digest(const uint8_t* data, std::size_t size);
// One line per event: "<channel> <size> <digest hex>".
uint64_t digest_log(std::ostream& out, const LogReader& reader, const ChannelFilter& filter);

}  // namespace ssm::logger
