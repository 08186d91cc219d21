#pragma once
// Writes LCM event logs: byte for byte what lcm::LogFile writes (header
// big-endian: magic, event number counted from 0 in each file, utime, channel
// length, payload length; then channel and payload), so lcm-logplayer,
// lcm-spy and every LCM log reader read them. Never overwrites: every file is
// created with O_EXCL.
//
// Events collect in a buffer of the writer's own and go to the kernel with
// writev() when it holds buffer_bytes, at flush() and at close():
//  - write() copies the payload into the buffer (the recorder's events);
//  - write_message() encodes an lcm-gen message straight into it;
//  - write_borrowed() copies nothing: the channel name and payload are
//    written from where they are (e.g. a LogStream chunk) and must stay
//    valid and unchanged until the next flush() (offline re-tracking copies
//    whole 38 MB logs this way).
//
// Rotation (split_bytes > 0): the files are FILE.0001, FILE.0002, ...; a new
// file starts before an event that would take the current one past
// split_bytes (each file holds whole events and at least one).
//
// Write errors (disk full, ...): flush() and close() throw WriteError naming
// the file. What the disk refused stays in the buffer (borrowed bytes are
// copied into it then) and goes out at the next flush, so the file is always
// the start of the log, never a cut-off event followed by more; nothing
// taken is lost. A write*() refuses an event (WriteError; it is not written)
// only while more than max_buffer_bytes wait for a refusing disk.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ssm::logger {

class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// FILE, or FILE.0001 for part 1 when splitting.
std::filesystem::path part_path(const std::filesystem::path& base, bool split, int part);

class LogWriter {
 public:
  struct Options {
    uint64_t split_bytes = 0;                          // 0: one file
    std::size_t buffer_bytes = std::size_t{64} << 10;  // written out when the buffer holds this much
    std::size_t max_buffer_bytes = std::size_t{64} << 20;
  };

  // Creates the first file. Throws WriteError when it exists (or cannot be
  // created), naming it.
  explicit LogWriter(std::filesystem::path base, uint64_t split_bytes = 0);
  LogWriter(std::filesystem::path base, Options options);
  ~LogWriter();  // writes what is buffered; errors are lost then (call close())
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  void write(std::string_view channel, int64_t utime, const void* data, std::size_t size);
  void write_borrowed(std::string_view channel, int64_t utime, const void* data, std::size_t size);
  template <class Msg>
  void write_message(std::string_view channel, int64_t utime, const Msg& m) {
    const int size = m.getEncodedSize();
    uint8_t* p = begin_event(channel, utime, static_cast<std::size_t>(size < 0 ? 0 : size));
    end_event(size >= 0 && m.encode(p, 0, size) == size, channel);  // throws when it did not encode
  }

  // Everything buffered to the kernel (the bytes are in the file for any
  // reader then). Throws WriteError when the disk refuses.
  void flush();
  // flush() and close the file; later writes throw. Throws WriteError.
  void close();

  const std::filesystem::path& current_path() const { return current_; }
  int parts() const { return part_; }
  uint64_t events() const { return events_; }
  uint64_t bytes() const { return total_bytes_; }        // of the events taken, over all parts
  std::size_t buffered_bytes() const { return buffered_; }  // taken, not yet in the file
  // Set when a next part could not be created: splitting stopped and the
  // current part keeps growing.
  const std::string& rotation_error() const { return rotation_error_; }

 private:
  // A run of bytes to write: in the buffer (external == nullptr) or borrowed.
  struct Piece {
    const uint8_t* external;
    std::size_t offset, len;
  };

  void open_part(int part);
  void prepare(std::string_view channel, std::size_t payload_bytes);  // checks, rotation; throws
  // The header (and the channel name) in the buffer; returns where it starts.
  std::size_t start_event(std::string_view channel, int64_t utime, std::size_t payload_bytes, bool with_channel);
  void add_buffered(std::size_t offset, std::size_t len);
  uint8_t* begin_event(std::string_view channel, int64_t utime, std::size_t payload_bytes);
  void end_event(bool encoded, std::string_view channel);
  void taken(std::size_t event_bytes);
  bool write_out();   // false (and error_ set) when the disk refused part of it
  void keep_unwritten(std::size_t first_piece);

  std::filesystem::path base_, current_;
  Options opt_;
  uint64_t split_bytes_;   // 0 once a rotation failed
  int fd_ = -1;
  int part_ = 0;
  uint64_t part_bytes_ = 0, part_events_ = 0, total_bytes_ = 0, events_ = 0;
  std::vector<uint8_t> buf_;
  std::vector<Piece> pieces_;
  std::size_t buffered_ = 0;
  std::size_t open_mark_ = 0;   // where the event begin_event() started is in buf_
  std::string error_, deferred_error_, rotation_error_;
};

}  // namespace ssm::logger
