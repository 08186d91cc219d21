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

namespace {

uint64_t be(const uint8_t* p, int n) { return logger::read_big_endian(p, n); }
using logger::hex32;

}  // namespace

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
  std::string msg = path_.string() + ": " + what + " at byte offset " + std::to_string(consumed_);
  msg += consumed_ == 0 ? " (not an LCM event log)"
                        : " (corrupt event after " + std::to_string(events_) + " good events)";
  throw logger::LogError(msg);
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
  if (!refill(logger::kEventHeaderBytes)) {
    // Check the magic on whatever part of it is present (as LogReader), so a
    // short file of garbage is rejected rather than taken for a cut-off event.
    const std::size_t have = std::min<std::size_t>(end_ - pos_, 4);
    for (std::size_t i = 0; i < have; ++i)
      if (chunk_[pos_ + i] != static_cast<uint8_t>(logger::kEventMagic >> (24 - 8 * i)))
        corrupt("bad event magic " + hex32(static_cast<uint32_t>(be(chunk_.data() + pos_, static_cast<int>(have)))));
    tail_bytes_ = end_ - pos_;
    return false;
  }
  const uint8_t* p = chunk_.data() + pos_;
  const auto magic = static_cast<uint32_t>(be(p, 4));
  if (magic != logger::kEventMagic) corrupt("bad event magic " + hex32(magic));
  const auto utime = static_cast<int64_t>(be(p + 12, 8));
  const auto chan_len = static_cast<int32_t>(be(p + 20, 4));
  const auto data_len = static_cast<int32_t>(be(p + 24, 4));
  if (chan_len <= 0 || chan_len > logger::kMaxChannelBytes)
    corrupt("impossible channel length " + std::to_string(chan_len));
  if (data_len < 0 || data_len > logger::kMaxPayloadBytes)
    corrupt("impossible payload length " + std::to_string(data_len));
  const std::size_t total =
      logger::kEventHeaderBytes + static_cast<std::size_t>(chan_len) + static_cast<std::size_t>(data_len);
  if (!refill(total)) {
    tail_bytes_ = end_ - pos_;
    return false;
  }
  p = chunk_.data() + pos_;   // refill may have moved the event to a new chunk
  const std::string_view chan(reinterpret_cast<const char*>(p + logger::kEventHeaderBytes),
                              static_cast<std::size_t>(chan_len));
  if (chan.find('\0') != std::string_view::npos) corrupt("channel name contains a NUL byte");
  ev.utime = utime;
  ev.channel_id = channel_id(chan);
  ev.channel = chan;
  ev.data = p + logger::kEventHeaderBytes + chan.size();
  ev.size = static_cast<std::size_t>(data_len);
  ev.offset = consumed_;
  pos_ += total;
  consumed_ += total;
  ++events_;
  return true;
}

}  // namespace ssm::tools
