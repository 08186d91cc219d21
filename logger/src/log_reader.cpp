#include "ssm/logger/log_reader.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <limits>
#include <cstring>
#include <unordered_map>

namespace ssm::logger {

namespace {

uint64_t be(const uint8_t* p, int n) { return read_big_endian(p, n); }

}  // namespace

LogReader::LogReader(const std::filesystem::path& path) : LogReader(path, Options{}) {}

LogReader::LogReader(const std::filesystem::path& path, Options options) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw LogError(path.string() + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw LogError(path.string() + ": not a regular file");
  }
  file_bytes_ = static_cast<uint64_t>(st.st_size);
  if (file_bytes_ > 0) {
    void* m = ::mmap(nullptr, file_bytes_, PROT_READ, MAP_PRIVATE, fd_, 0);
    if (m == MAP_FAILED) {
      ::close(fd_);
      throw LogError(path.string() + ": cannot map: " + std::strerror(errno));
    }
    ::madvise(m, file_bytes_, MADV_SEQUENTIAL);
    map_ = static_cast<const uint8_t*>(m);
  }
  try {
    build_index(options.stop_at_corruption);
  } catch (...) {
    if (map_) ::munmap(const_cast<uint8_t*>(map_), file_bytes_);
    ::close(fd_);
    throw;
  }
}

LogReader::~LogReader() {
  if (map_) ::munmap(const_cast<uint8_t*>(map_), file_bytes_);
  if (fd_ >= 0) ::close(fd_);
}

void LogReader::build_index(bool stop_at_corruption) {
  std::unordered_map<std::string_view, uint32_t> ids;
  uint64_t off = 0;
  const auto corrupt = [&](const std::string& what) {
    std::string msg = event_error_message(path_.string(), off, index_.size(), what);
    if (!stop_at_corruption) throw LogError(msg);
    corruption_ = msg;
  };
  while (off < file_bytes_) {
    const uint64_t left = file_bytes_ - off;
    const ParsedEvent e = parse_event(map_ + off, static_cast<std::size_t>(left));
    if (e.status == EventStatus::kIncomplete) { tail_bytes_ = left; return; }
    if (!e.ok()) {
      corrupt(event_error_text(e));
      return;
    }
    const std::string_view chan = e.channel;
    const int64_t utime = e.utime;
    auto it = ids.find(chan);
    if (it == ids.end()) {
      channels_.emplace_back(chan);
      it = ids.emplace(chan, static_cast<uint32_t>(channels_.size() - 1)).first;
    }
    if (!index_.empty() && utime < index_.back().utime) monotonic_ = false;
    index_.push_back({utime, off, it->second, static_cast<uint32_t>(e.size)});
    off += e.bytes;
  }
}

EventView LogReader::event(std::size_t i) const {
  const IndexEntry& e = index_.at(i);
  const uint8_t* p = map_ + e.offset;
  const std::string& chan = channels_[e.channel_id];
  EventView v;
  v.eventnum = static_cast<int64_t>(be(p + 4, 8));
  v.utime = e.utime;
  v.channel = chan;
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
