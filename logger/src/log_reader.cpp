#include "ssm/logger/log_reader.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>

namespace ssm::logger {

// ---- LogStream ----

LogStream::LogStream(const std::filesystem::path& path) : LogStream(path, Options{}) {}

LogStream::LogStream(const std::filesystem::path& path, Options options) : path_(path), opt_(options) {
  opt_.chunk_bytes = std::max<std::size_t>(opt_.chunk_bytes, 4096);
  open_file();
  ::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
}

LogStream::LogStream(const std::filesystem::path& path, bool stop_at_corruption, Mapped) : path_(path) {
  opt_.stop_at_corruption = stop_at_corruption;
  open_file();
  if (file_bytes_ == 0) return;
  void* m = ::mmap(nullptr, file_bytes_, PROT_READ, MAP_PRIVATE, fd_, 0);
  if (m == MAP_FAILED) {
    const int err = errno;
    ::close(fd_);
    throw LogError(path_.string() + ": cannot map: " + std::strerror(err));
  }
  ::madvise(m, file_bytes_, MADV_SEQUENTIAL);
  map_ = static_cast<const uint8_t*>(m);
  end_ = static_cast<std::size_t>(file_bytes_);
  read_bytes_ = file_bytes_;
}

LogStream::~LogStream() {
  if (map_) ::munmap(const_cast<uint8_t*>(map_), file_bytes_);
  if (fd_ >= 0) ::close(fd_);
}

void LogStream::open_file() {
  fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw LogError(path_.string() + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw LogError(path_.string() + ": not a regular file");
  }
  file_bytes_ = static_cast<uint64_t>(st.st_size);
}

bool LogStream::stop_at(const std::string& what) {
  const std::string msg = event_error_message(path_.string(), consumed_, events_, what);
  if (!opt_.stop_at_corruption) throw LogError(msg);
  corruption_ = msg;
  done_ = true;
  return false;
}

bool LogStream::refill(std::size_t need) {
  if (read_bytes_ >= file_bytes_) return false;   // mapped, or all read
  // The other chunk starts with the unparsed rest of this one (the start of
  // an event); every event of this one has been returned: it is released.
  const std::size_t carry = end_ - pos_;
  const uint64_t left = file_bytes_ - read_bytes_;
  // Never larger than what the file still holds: a length running past the
  // end is a cut-off event, not a reason to allocate.
  const std::size_t want = std::max<std::size_t>(
      opt_.chunk_bytes, static_cast<std::size_t>(std::min<uint64_t>(need, carry + left)));
  spare_.resize(want);
  if (carry > 0) std::memcpy(spare_.data(), chunk_.data() + pos_, carry);
  if (release_hook_) release_hook_();
  std::swap(chunk_, spare_);
  pos_ = 0;
  end_ = carry;
  while (end_ < chunk_.size() && read_bytes_ < file_bytes_) {
    const std::size_t ask = static_cast<std::size_t>(std::min<uint64_t>(chunk_.size() - end_, file_bytes_ - read_bytes_));
    const ssize_t r = ::read(fd_, chunk_.data() + end_, ask);
    if (r < 0) {
      if (errno == EINTR) continue;
      throw LogError(path_.string() + ": read failed at byte offset " + std::to_string(read_bytes_) + ": " +
                     std::strerror(errno));
    }
    if (r == 0) {   // the file shrank since it was opened: it ends here
      file_bytes_ = read_bytes_;
      break;
    }
    end_ += static_cast<std::size_t>(r);
    read_bytes_ += static_cast<uint64_t>(r);
  }
  return end_ - pos_ >= need;
}

uint32_t LogStream::channel_id(std::string_view name) {
  // Logs have a few dozen channels at most: a scan beats hashing every event.
  for (std::size_t i = 0; i < channels_.size(); ++i)
    if (channels_[i] == name) return static_cast<uint32_t>(i);
  channels_.emplace_back(name);
  return static_cast<uint32_t>(channels_.size() - 1);
}

bool LogStream::next(EventView& ev) {
  if (done_) return false;
  // The format rules are parse_event's; this only refills until the event is
  // whole or the file ends (then it is a cut-off last event). A refill that
  // falls short is parsed once more: the bytes it added may show garbage.
  ParsedEvent e;
  for (bool more = true;;) {
    e = parse_event(bytes() + pos_, end_ - pos_);
    if (e.status != EventStatus::kIncomplete) break;
    if (!more) {
      tail_bytes_ = end_ - pos_;
      done_ = true;
      return false;
    }
    more = refill(e.bytes);
  }
  if (!e.ok()) return stop_at(event_error_text(e));
  ev.eventnum = e.eventnum;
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

// ---- LogReader ----

LogReader::LogReader(const std::filesystem::path& path) : LogReader(path, Options{}) {}

LogReader::LogReader(const std::filesystem::path& path, Options options)
    : file_(path, options.stop_at_corruption, LogStream::Mapped{}) {
  EventView ev;
  while (file_.next(ev)) {
    if (!index_.empty() && ev.utime < index_.back().utime) monotonic_ = false;
    index_.push_back({ev.utime, ev.offset, ev.channel_id, static_cast<uint32_t>(ev.size)});
  }
}

EventView LogReader::event(std::size_t i) const {
  const IndexEntry& e = index_.at(i);
  const uint8_t* p = file_.mapping() + e.offset;
  const std::string& chan = file_.channels()[e.channel_id];
  EventView v;
  v.eventnum = static_cast<int64_t>(read_big_endian(p + 4, 8));
  v.utime = e.utime;
  v.channel_id = e.channel_id;
  v.channel = std::string_view(reinterpret_cast<const char*>(p + kEventHeaderBytes), chan.size());
  v.data = p + kEventHeaderBytes + chan.size();
  v.size = e.size;
  v.offset = e.offset;
  return v;
}

double LogReader::duration_s() const {
  return index_.empty() ? 0.0 : static_cast<double>(end_utime() - start_utime()) * 1e-6;
}

std::size_t LogReader::lower_bound(int64_t utime) const {
  if (monotonic_) {
    const auto it = std::lower_bound(index_.begin(), index_.end(), utime,
                                     [](const IndexEntry& e, int64_t t) { return e.utime < t; });
    return static_cast<std::size_t>(it - index_.begin());
  }
  for (std::size_t i = 0; i < index_.size(); ++i)
    if (index_[i].utime >= utime) return i;
  return index_.size();
}

int64_t LogReader::utime_at(double seconds_from_start) const {
  // Saturates, so that --end inf (or a huge value) means "to the end".
  const double us = std::round(seconds_from_start * 1e6) + static_cast<double>(start_utime());
  if (std::isnan(us)) return start_utime();
  if (us >= 9.2e18) return std::numeric_limits<int64_t>::max();
  if (us <= -9.2e18) return std::numeric_limits<int64_t>::min();
  return static_cast<int64_t>(us);
}

}  // namespace ssm::logger
