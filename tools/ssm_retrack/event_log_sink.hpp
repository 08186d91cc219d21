#pragma once
// Fast writer of LCM event logs for offline re-tracking: the same bytes as
// logger::LogWriter / lcm::LogFile (header big-endian: magic, eventnum counted
// from 0, utime, channel length, payload length; then channel and payload),
// but without stdio and without copying events that are already in memory.
//
// Copied events are not copied again in user space: the writer keeps a
// pointer to their channel name and payload (in the chunk of the input log
// they were read into, where the payload follows the channel name) and hands
// them to writev() next to a fresh header with the new event number. New messages are encoded
// straight into the writer's own buffer. Events are grouped in batches; with
// `thread` a writer thread does the system calls (2 cores: read and track on
// one, write on the other) behind a bounded queue that blocks the producer
// when full (back-pressure: offline, nothing is ever dropped). No per-event
// allocation once the batches have grown to their working size.
//
// Never overwrites (O_EXCL). Errors (disk full, ...) throw
// logger::WriteError naming the file, at the next batch or at finish().
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "ssm/logger/log_writer.hpp"

namespace ssm::tools {

class EventLogSink {
 public:
  struct Options {
    bool writer_thread = false;
    std::size_t batch_bytes = std::size_t{1} << 20;  // a batch is written when it holds this much
    std::size_t max_queued_batches = 3;              // then the producer waits for the writer
  };

  // Creates the file; throws logger::WriteError when it exists or cannot be created.
  EventLogSink(std::filesystem::path path, Options options);
  explicit EventLogSink(std::filesystem::path path) : EventLogSink(std::move(path), Options{}) {}
  ~EventLogSink();  // stops the writer; does not report errors (call finish())
  EventLogSink(const EventLogSink&) = delete;
  EventLogSink& operator=(const EventLogSink&) = delete;

  // An event whose channel name (channel.size() bytes) starts at
  // `channel_then_payload` and is followed by its `payload_bytes`; that memory
  // must stay valid and unchanged until finish() returns.
  void copy(std::string_view channel, int64_t utime, const uint8_t* channel_then_payload,
            std::size_t payload_bytes);

  // An LCM message (any lcm-gen type), encoded into the writer's buffer.
  template <class Msg>
  void write_message(std::string_view channel, int64_t utime, const Msg& m) {
    const int size = m.getEncodedSize();
    uint8_t* p = reserve_new(channel, utime, static_cast<std::size_t>(size));
    if (m.encode(p, 0, size) != size) throw logger::WriteError(path_.string() + ": cannot encode a message on " +
                                                               std::string(channel));
    commit_new();
  }

  // The current batch takes `buffer` along (copy() calls of this batch and
  // earlier ones may point into it) and is handed to the writer when it holds
  // batch_bytes. Once written, the buffer comes back from spare_buffer():
  // input chunks are recycled, not reallocated.
  void end_batch_with(std::vector<uint8_t>&& buffer);
  // A buffer given back after writing, or an empty one.
  std::vector<uint8_t> spare_buffer();

  // Writes everything, stops the writer, closes; throws logger::WriteError
  // when any write failed.
  void finish();

  uint64_t events() const { return events_; }
  uint64_t bytes() const { return bytes_; }
  // Seconds the producer waited for a free batch (the writer was behind).
  double producer_wait_s() const { return wait_s_; }

 private:
  struct Piece {
    const uint8_t* external;  // nullptr: arena[offset, offset + len)
    std::size_t offset, len;
  };
  struct Batch {
    std::vector<uint8_t> arena;  // headers and encoded messages
    std::vector<Piece> pieces;
    std::size_t bytes = 0;
    std::vector<std::vector<uint8_t>> inputs;  // memory that copied events point into (optional)
    void clear() {
      arena.clear();
      pieces.clear();
      bytes = 0;
    }
  };

  void header(std::string_view channel, int64_t utime, std::size_t payload_bytes);
  void add_arena(std::size_t offset, std::size_t len);
  uint8_t* reserve_new(std::string_view channel, int64_t utime, std::size_t size);
  void commit_new();
  void end_event(std::size_t event_bytes);
  void seal();                      // hands the current batch to the writer
  void write_batch(const Batch& b); // the system calls; throws WriteError
  void writer_loop();
  void check_error();

  std::filesystem::path path_;
  Options opt_;
  int fd_ = -1;
  uint64_t events_ = 0, bytes_ = 0;
  double wait_s_ = 0.0;
  std::unique_ptr<Batch> cur_;
  std::size_t pending_offset_ = 0, pending_len_ = 0;  // the message being encoded

  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::unique_ptr<Batch>> full_, free_;
  std::vector<std::vector<uint8_t>> spare_inputs_;
  std::size_t in_flight_ = 0;  // batches queued or being written
  bool stop_ = false, finished_ = false;
  std::string error_;
  std::thread writer_;
};

}  // namespace ssm::tools
