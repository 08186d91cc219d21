#include "ssm/logger/log_writer.hpp"

#include <fcntl.h>
#include <limits.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "ssm/logger/event_format.hpp"

namespace ssm::logger {

namespace {

void put_be(uint8_t* p, uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) {
    p[i] = static_cast<uint8_t>(v & 0xff);
    v >>= 8;
  }
}

constexpr int kMaxIov = IOV_MAX < 1024 ? IOV_MAX : 1024;
// Two pieces per event at most: a flush takes a few writev() calls.
constexpr std::size_t kMaxPieces = 8 * kMaxIov;

}  // namespace

std::filesystem::path part_path(const std::filesystem::path& base, bool split, int part) {
  if (!split) return base;
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, ".%04d", part);
  return std::filesystem::path(base.string() + suffix);
}

LogWriter::LogWriter(std::filesystem::path base, uint64_t split_bytes)
    : LogWriter(std::move(base), Options{split_bytes}) {}

LogWriter::LogWriter(std::filesystem::path base, Options options)
    : base_(std::move(base)), opt_(options), split_bytes_(options.split_bytes) {
  open_part(1);
}

LogWriter::~LogWriter() {
  if (fd_ < 0) return;
  write_out();
  ::close(fd_);
}

void LogWriter::open_part(int part) {
  const std::filesystem::path path = part_path(base_, split_bytes_ > 0, part);
  // O_EXCL makes "refuse to overwrite" race-free.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == EEXIST) throw WriteError(path.string() + ": exists; refusing to overwrite it");
    throw WriteError(path.string() + ": cannot create: " + std::strerror(errno));
  }
  // The part before is complete (prepare() wrote it out); its close error is
  // reported by the next flush().
  if (fd_ >= 0 && ::close(fd_) != 0) deferred_error_ = current_.string() + ": close failed: " + std::strerror(errno);
  fd_ = fd;
  current_ = path;
  part_ = part;
  part_bytes_ = 0;
  part_events_ = 0;
}

void LogWriter::prepare(std::string_view channel, std::size_t payload_bytes) {
  if (fd_ < 0) throw WriteError(current_.string() + ": closed");
  // Never write what a reader would call corruption (event_format.hpp).
  if (channel.empty() || channel.size() > static_cast<std::size_t>(kMaxChannelBytes) ||
      channel.find('\0') != std::string_view::npos)
    throw WriteError(current_.string() + ": cannot write an event on channel '" + std::string(channel) +
                     "' (1 to " + std::to_string(kMaxChannelBytes) + " bytes, no NUL)");
  if (payload_bytes > static_cast<uint64_t>(kMaxPayloadBytes))
    throw WriteError(current_.string() + ": cannot write a " + std::to_string(payload_bytes) + "-byte payload on " +
                     std::string(channel));
  if (buffered_ > opt_.max_buffer_bytes && !write_out())
    throw WriteError(error_ + "; " + std::to_string(buffered_) + " bytes wait: event on " + std::string(channel) +
                     " dropped");
  const uint64_t event_bytes = kEventHeaderBytes + channel.size() + payload_bytes;
  // The next part starts once everything of this one is in the file.
  if (split_bytes_ > 0 && part_bytes_ > 0 && part_bytes_ + event_bytes > split_bytes_ && write_out()) {
    try {
      open_part(part_ + 1);
    } catch (const WriteError& e) {
      // Keep recording into the current part rather than lose every event.
      split_bytes_ = 0;
      rotation_error_ = e.what();
    }
  }
}

std::size_t LogWriter::start_event(std::string_view channel, int64_t utime, std::size_t payload_bytes,
                                   bool with_channel) {
  prepare(channel, payload_bytes);
  const std::size_t mark = buf_.size();
  buf_.resize(mark + kEventHeaderBytes);
  uint8_t* h = buf_.data() + mark;
  put_be(h, kEventMagic, 4);
  put_be(h + 4, part_events_, 8);  // as lcm::LogFile: each file counts its events from 0
  put_be(h + 12, static_cast<uint64_t>(utime), 8);
  put_be(h + 20, channel.size(), 4);
  put_be(h + 24, payload_bytes, 4);
  if (with_channel) buf_.insert(buf_.end(), channel.begin(), channel.end());
  return mark;
}

void LogWriter::add_buffered(std::size_t offset, std::size_t len) {
  if (len == 0) return;
  if (!pieces_.empty() && !pieces_.back().external && pieces_.back().offset + pieces_.back().len == offset)
    pieces_.back().len += len;  // contiguous in the buffer: one piece
  else
    pieces_.push_back({nullptr, offset, len});
}

void LogWriter::taken(std::size_t event_bytes) {
  ++part_events_;
  ++events_;
  part_bytes_ += event_bytes;
  total_bytes_ += event_bytes;
  buffered_ += event_bytes;
  // A refusal here stays buffered; flush() reports it.
  if (buffered_ >= opt_.buffer_bytes || pieces_.size() >= kMaxPieces) write_out();
}

void LogWriter::write(std::string_view channel, int64_t utime, const void* data, std::size_t size) {
  const std::size_t mark = start_event(channel, utime, size, true);
  const auto* d = static_cast<const uint8_t*>(data);
  if (size > 0) buf_.insert(buf_.end(), d, d + size);
  add_buffered(mark, buf_.size() - mark);
  taken(buf_.size() - mark);
}

void LogWriter::write_borrowed(std::string_view channel, int64_t utime, const void* data, std::size_t size) {
  const auto* d = static_cast<const uint8_t*>(data);
  // In a log's memory the payload follows the channel name: one piece.
  const bool contiguous = reinterpret_cast<const uint8_t*>(channel.data()) + channel.size() == d;
  const std::size_t mark = start_event(channel, utime, size, !contiguous);
  add_buffered(mark, buf_.size() - mark);
  if (contiguous)
    pieces_.push_back({reinterpret_cast<const uint8_t*>(channel.data()), 0, channel.size() + size});
  else if (size > 0)
    pieces_.push_back({d, 0, size});
  taken(kEventHeaderBytes + channel.size() + size);
}

uint8_t* LogWriter::begin_event(std::string_view channel, int64_t utime, std::size_t payload_bytes) {
  open_mark_ = start_event(channel, utime, payload_bytes, true);
  buf_.resize(buf_.size() + payload_bytes);
  return buf_.data() + buf_.size() - payload_bytes;
}

void LogWriter::end_event(bool encoded, std::string_view channel) {
  if (!encoded) {
    buf_.resize(open_mark_);
    throw WriteError(current_.string() + ": cannot encode a message on " + std::string(channel));
  }
  add_buffered(open_mark_, buf_.size() - open_mark_);
  taken(buf_.size() - open_mark_);
}

bool LogWriter::write_out() {
  iovec iov[kMaxIov];
  std::size_t i = 0;  // the first piece not wholly written
  while (i < pieces_.size()) {
    int n = 0;
    for (; n < kMaxIov && i + static_cast<std::size_t>(n) < pieces_.size(); ++n) {
      const Piece& p = pieces_[i + static_cast<std::size_t>(n)];
      iov[n].iov_base = const_cast<uint8_t*>(p.external ? p.external : buf_.data() + p.offset);
      iov[n].iov_len = p.len;
    }
    const ssize_t w = ::writev(fd_, iov, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      error_ = current_.string() + ": write failed: " + (w < 0 ? std::strerror(errno) : "nothing written");
      keep_unwritten(i);
      return false;
    }
    // writev may write less than asked (a full disk, a signal): on from there.
    auto done = static_cast<std::size_t>(w);
    buffered_ -= done;
    while (done > 0) {
      Piece& p = pieces_[i];
      if (done >= p.len) {
        done -= p.len;
        ++i;
        continue;
      }
      if (p.external)
        p.external += done;
      else
        p.offset += done;
      p.len -= done;
      done = 0;
    }
  }
  pieces_.clear();
  buf_.clear();
  error_.clear();
  return true;
}

void LogWriter::keep_unwritten(std::size_t first) {
  pieces_.erase(pieces_.begin(), pieces_.begin() + static_cast<std::ptrdiff_t>(first));
  // Borrowed bytes may be reused once write*() or flush() returns: copied.
  for (Piece& p : pieces_) {
    if (!p.external) continue;
    const std::size_t at = buf_.size();
    buf_.insert(buf_.end(), p.external, p.external + p.len);
    p = {nullptr, at, p.len};
  }
}

void LogWriter::flush() {
  if (fd_ < 0) throw WriteError(current_.string() + ": closed");
  const bool ok = write_out();
  if (!deferred_error_.empty()) {
    std::string e;
    e.swap(deferred_error_);
    throw WriteError(e);
  }
  if (!ok) throw WriteError(error_);
}

void LogWriter::close() {
  if (fd_ < 0) return;
  flush();
  const int r = ::close(fd_);
  fd_ = -1;
  if (r != 0) throw WriteError(current_.string() + ": close failed: " + std::strerror(errno));
}

}  // namespace ssm::logger
