#pragma once
// Reads LCM event logs (the format lcm-logger and lcm::LogFile write):
// builds a time index of every event (utime -> file offset) once, then gives
// random access and seeking by time. Reusable by every tool that reads logs.
//
// Robustness: a file cut mid-event (crash, full disk) reads back up to its
// last whole event and reports the ignored tail; anything else that is not a
// valid event (bad magic, impossible lengths) throws LogError naming the
// file and byte offset. The file is memory-mapped read-only.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ssm/logger/event_format.hpp"

namespace ssm::logger {

class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IndexEntry {
  int64_t utime = 0;        // event timestamp (receive time), us since epoch
  uint64_t offset = 0;      // of the event header in the file
  uint32_t channel_id = 0;  // into LogReader::channels()
  uint32_t size = 0;        // payload bytes
};

struct EventView {
  int64_t eventnum = 0;
  int64_t utime = 0;
  std::string_view channel;
  const uint8_t* data = nullptr;
  std::size_t size = 0;
  uint64_t offset = 0;
};

class LogReader {
 public:
  struct Options {
    // When true, an invalid event ends the index there (recorded in
    // corruption()) instead of throwing: for salvaging damaged logs.
    bool stop_at_corruption = false;
  };

  explicit LogReader(const std::filesystem::path& path);  // default Options
  LogReader(const std::filesystem::path& path, Options options);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::size_t size() const { return index_.size(); }
  bool empty() const { return index_.empty(); }
  const std::vector<IndexEntry>& index() const { return index_; }
  const std::vector<std::string>& channels() const { return channels_; }
  EventView event(std::size_t i) const;

  uint64_t file_bytes() const { return file_bytes_; }
  uint64_t truncated_tail_bytes() const { return tail_bytes_; }  // ignored partial event
  const std::string& corruption() const { return corruption_; }  // empty when none

  // Timestamps of the first and last event; 0 for an empty log.
  int64_t start_utime() const { return index_.empty() ? 0 : index_.front().utime; }
  int64_t end_utime() const { return index_.empty() ? 0 : index_.back().utime; }
  double duration_s() const;
  // True when event timestamps never decrease in file order.
  bool monotonic() const { return monotonic_; }

  // Index of the first event (in file order) whose utime >= utime;
  // size() when none. Binary search on monotonic logs.
  std::size_t lower_bound(int64_t utime) const;
  // Seconds from the log's start (first event) to utime and back.
  int64_t utime_at(double seconds_from_start) const;

 private:
  void build_index(bool stop_at_corruption);

  std::filesystem::path path_;
  int fd_ = -1;
  const uint8_t* map_ = nullptr;
  uint64_t file_bytes_ = 0;
  uint64_t tail_bytes_ = 0;
  bool monotonic_ = true;
  std::string corruption_;
  std::vector<IndexEntry> index_;
  std::vector<std::string> channels_;
};

}  // namespace ssm::logger
