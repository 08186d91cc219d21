#include "log_stream.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "ssm/logger/log_reader.hpp"

namespace ssm::tools {

LogStream::LogStream(const std::filesystem::path& path, Hooks hooks, std::size_t chunk_bytes)
    : path_(path), hooks_(std::move(hooks)), chunk_bytes_(std::max<std::size_t>(chunk_bytes, 4096)) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw logger::LogError(path.string() + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw logger::LogError(path.string() + ": not a regular file");
  }
  file_bytes_ = static_cast<uint64_t>(st.st_size);
  ::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
}

LogStream::~LogStream() {
  if (fd_ >= 0) ::close(fd_);
}

void LogStream::corrupt(const std::string& what) const {
  throw logger::LogError(logger::event_error_message(path_.string(), consumed_, events_, what));
}

bool LogStream::refill(std::size_t need) {
  if (end_ - pos_ >= need) return true;
  if (eof_) return false;
  // A new chunk starts with the unread rest of this one (part of an event);
  // every event of this one has been returned, so it can go.
  Chunk next = hooks_.new_chunk ? hooks_.new_chunk() : std::move(spare_);
  const std::size_t carry = end_ - pos_;
  next.resize(std::max(chunk_bytes_, need));
  if (carry > 0) std::memcpy(next.data(), chunk_.data() + pos_, carry);
  if (hooks_.on_chunk_done && !chunk_.empty())
    hooks_.on_chunk_done(std::move(chunk_));
  else
    spare_ = std::move(chunk_);
  chunk_ = std::move(next);
  pos_ = 0;
  end_ = carry;
  while (end_ < chunk_.size()) {
    const ssize_t r = ::read(fd_, chunk_.data() + end_, chunk_.size() - end_);
    if (r < 0) {
      if (errno == EINTR) continue;
      throw logger::LogError(path_.string() + ": read failed at byte offset " +
                             std::to_string(consumed_ + end_) + ": " + std::strerror(errno));
    }
    if (r == 0) {
      eof_ = true;
      break;
    }
    end_ += static_cast<std::size_t>(r);
  }
  return end_ - pos_ >= need;
}

uint32_t LogStream::channel_id(std::string_view name) {
  for (std::size_t i = 0; i < channels_.size(); ++i)
    if (channels_[i] == name) return static_cast<uint32_t>(i);
  channels_.emplace_back(name);
  return static_cast<uint32_t>(channels_.size() - 1);
}

bool LogStream::next(StreamEvent& ev) {
  // The format rules are logger::parse_event's; this only refills the chunk
  // until the event is whole (or the file ends: a cut-off last event).
  logger::ParsedEvent e;
  bool more = true;
  while ((e = logger::parse_event(chunk_.data() + pos_, end_ - pos_)).status == logger::EventStatus::kIncomplete) {
    if (!more) {
      tail_bytes_ = end_ - pos_;
      return false;
    }
    more = refill(e.bytes);
  }
  if (!e.ok()) corrupt(logger::event_error_text(e));
  ev.utime = e.utime;
  ev.channel_id = channel_id(e.channel);
  ev.channel = e.channel;
  ev.data = e.data;
  ev.size = e.size;
  ev.offset = consumed_;
  pos_ += e.bytes;
  consumed_ += e.bytes;
  ++events_;
  return true;
}

}  // namespace ssm::tools
