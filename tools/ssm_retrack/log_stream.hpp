#pragma once
// Reads an LCM event log front to back in one pass with read() into small
// reused chunks (128 KB: 64-256 KB measured best, 1 MB worse), for offline
// re-tracking. logger::LogReader maps the file and indexes every event
// before the first one can be used; on the 2-core
// VM of this project mapping pages is expensive (a 38 MB trial log: 26-40 ms
// to touch its mapping, 5-9 ms to read() it through a 256 KB buffer), and
// re-tracking needs no random access. The format checks and error wording
// are logger::parse_event's, shared with LogReader (bad magic, impossible
// lengths, NUL in a channel name throw logger::LogError naming the file and
// byte offset; a cut-off last event is ignored and counted in tail_bytes()).
//
// Chunks: the bytes of an event stay valid until the chunk holding them is
// handed to `on_chunk_done` (called from next() once every event of the
// chunk has been returned); `new_chunk` supplies the buffers. By default
// chunks are recycled. This lets EventLogSink write copied events straight
// from the chunk they were read into.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace ssm::tools {

struct StreamEvent {
  int64_t utime = 0;
  uint32_t channel_id = 0;      // into LogStream::channels(), in order of first appearance
  std::string_view channel;     // in the chunk: the payload follows it
  const uint8_t* data = nullptr;
  std::size_t size = 0;
  uint64_t offset = 0;          // of the event header in the file
};

class LogStream {
 public:
  using Chunk = std::vector<uint8_t>;
  struct Hooks {
    std::function<Chunk()> new_chunk;               // default: a recycled or new buffer
    std::function<void(Chunk&&)> on_chunk_done;     // default: recycled
  };

  // Throws logger::LogError when the file cannot be opened.
  explicit LogStream(const std::filesystem::path& path, Hooks hooks = {},
                     std::size_t chunk_bytes = std::size_t{128} << 10);
  ~LogStream();
  LogStream(const LogStream&) = delete;
  LogStream& operator=(const LogStream&) = delete;

  // The next whole event; false at the end of the file. Throws logger::LogError
  // on a corrupt event or a read error.
  bool next(StreamEvent& ev);
  // Before the first next(): so that the stream can be declared before what the hooks use.
  void set_hooks(Hooks hooks) { hooks_ = std::move(hooks); }

  const std::vector<std::string>& channels() const { return channels_; }
  uint64_t file_bytes() const { return file_bytes_; }
  uint64_t bytes_read() const { return consumed_; }   // offset of the next event
  uint64_t events() const { return events_; }
  uint64_t tail_bytes() const { return tail_bytes_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  bool refill(std::size_t need);   // false at end of file
  [[noreturn]] void corrupt(const std::string& what) const;
  uint32_t channel_id(std::string_view name);

  std::filesystem::path path_;
  Hooks hooks_;
  std::size_t chunk_bytes_;
  int fd_ = -1;
  uint64_t file_bytes_ = 0;
  Chunk chunk_, spare_;
  std::size_t pos_ = 0, end_ = 0;   // unread bytes of chunk_: [pos_, end_)
  uint64_t consumed_ = 0, events_ = 0, tail_bytes_ = 0;
  bool eof_ = false;
  std::vector<std::string> channels_;
};

}  // namespace ssm::tools
