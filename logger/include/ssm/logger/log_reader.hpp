#pragma once
// Reads LCM event logs (the format lcm-logger and lcm::LogFile write). One
// implementation, used two ways:
//  - LogStream: front to back in one pass, read() into two recycled chunks;
//    no index, no mapping. For whatever reads a log once (offline
//    re-tracking): on this project's 2-core VM mapping pages is expensive
//    (a 38 MB trial log: 26-40 ms to touch its mapping, 5-9 ms to read() it).
//  - LogReader: a time index of every event (utime -> file offset), random
//    access and seeking by time, for the log tools, replay, report, viewer.
//    The index is built by one LogStream pass over the file mapped read-only.
//
// Robustness, the same for both (the checks and wording are parse_event /
// event_error_message): a file cut mid-event (crash, full disk) reads up to
// its last whole event and reports the ignored tail; anything else that is
// not a valid event throws LogError naming the file and byte offset, or,
// with stop_at_corruption, ends the log there (recorded in corruption()),
// for salvaging damaged logs. A log is read as it was when opened: a file
// still being written is read up to its size then.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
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

struct EventView {
  int64_t eventnum = 0;
  int64_t utime = 0;            // event timestamp (receive time), us since epoch
  uint32_t channel_id = 0;      // into channels(), in order of first appearance
  std::string_view channel;     // in the reader's memory, followed by the payload (as in the file)
  const uint8_t* data = nullptr;
  std::size_t size = 0;
  uint64_t offset = 0;          // of the event header in the file
};

class LogStream {
 public:
  struct Options {
    bool stop_at_corruption = false;
    std::size_t chunk_bytes = std::size_t{128} << 10;   // 64-256 KB measured best here, 1 MB worse
  };

  // Throws LogError when the file cannot be opened or is not a regular file.
  explicit LogStream(const std::filesystem::path& path);
  LogStream(const std::filesystem::path& path, Options options);
  ~LogStream();
  LogStream(const LogStream&) = delete;
  LogStream& operator=(const LogStream&) = delete;

  // The next whole event; false at the end (or at corruption with
  // stop_at_corruption). Throws LogError on a corrupt event or a read error.
  // The event's bytes stay valid until its chunk is released (see below).
  bool next(EventView& ev);

  // Called before the chunk holding the events returned so far is reused
  // (from within next()): whoever still points into them (a LogWriter that
  // borrowed them: LogWriter::flush()) is done with them when it returns.
  void on_chunk_release(std::function<void()> hook) { release_hook_ = std::move(hook); }

  const std::filesystem::path& path() const { return path_; }
  const std::vector<std::string>& channels() const { return channels_; }
  uint64_t file_bytes() const { return file_bytes_; }
  uint64_t next_offset() const { return consumed_; }   // where the next event starts
  uint64_t events() const { return events_; }          // returned so far
  uint64_t truncated_tail_bytes() const { return tail_bytes_; }   // the ignored cut-off event, at the end
  const std::string& corruption() const { return corruption_; }   // empty when none

 private:
  friend class LogReader;
  struct Mapped {};
  // The whole file mapped: no refills, events valid as long as the stream.
  LogStream(const std::filesystem::path& path, bool stop_at_corruption, Mapped);
  const uint8_t* mapping() const { return map_; }

  void open_file();
  const uint8_t* bytes() const { return map_ ? map_ : chunk_.data(); }
  bool refill(std::size_t need);   // false when the file holds no more
  bool stop_at(const std::string& what);
  uint32_t channel_id(std::string_view name);

  std::filesystem::path path_;
  Options opt_;
  int fd_ = -1;
  uint64_t file_bytes_ = 0, read_bytes_ = 0;
  const uint8_t* map_ = nullptr;
  std::vector<uint8_t> chunk_, spare_;
  std::size_t pos_ = 0, end_ = 0;   // unparsed bytes: [pos_, end_) of bytes()
  uint64_t consumed_ = 0, events_ = 0, tail_bytes_ = 0;
  bool done_ = false;
  std::string corruption_;
  std::vector<std::string> channels_;
  std::function<void()> release_hook_;
};

struct IndexEntry {
  int64_t utime = 0;        // event timestamp (receive time), us since epoch
  uint64_t offset = 0;      // of the event header in the file
  uint32_t channel_id = 0;  // into LogReader::channels()
  uint32_t size = 0;        // payload bytes
};

class LogReader {
 public:
  struct Options {
    bool stop_at_corruption = false;   // an invalid event ends the index there (corruption())
  };

  explicit LogReader(const std::filesystem::path& path);  // default Options
  LogReader(const std::filesystem::path& path, Options options);
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  const std::filesystem::path& path() const { return file_.path(); }
  std::size_t size() const { return index_.size(); }
  bool empty() const { return index_.empty(); }
  const std::vector<IndexEntry>& index() const { return index_; }
  const std::vector<std::string>& channels() const { return file_.channels(); }
  // Valid as long as the reader.
  EventView event(std::size_t i) const;

  uint64_t file_bytes() const { return file_.file_bytes(); }
  uint64_t truncated_tail_bytes() const { return file_.truncated_tail_bytes(); }
  const std::string& corruption() const { return file_.corruption(); }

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
  LogStream file_;   // mapped; it read the index
  bool monotonic_ = true;
  std::vector<IndexEntry> index_;
};

}  // namespace ssm::logger
