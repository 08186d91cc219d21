#include "ssm/logger/log_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "ssm/logger/log_reader.hpp"

namespace ssm::logger {

std::filesystem::path part_path(const std::filesystem::path& base, bool split, int part) {
  if (!split) return base;
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, ".%04d", part);
  return std::filesystem::path(base.string() + suffix);
}

LogWriter::LogWriter(std::filesystem::path base, uint64_t split_bytes)
    : base_(std::move(base)), split_bytes_(split_bytes) {
  open_part(1);
}

LogWriter::~LogWriter() {
  if (file_) std::fflush(file_->getFilePtr());
}

void LogWriter::open_part(int part) {
  const std::filesystem::path path = part_path(base_, split_bytes_ > 0, part);
  // O_EXCL makes "refuse to overwrite" race-free; LogFile then reopens the
  // (empty) file we own.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == EEXIST) throw WriteError(path.string() + ": exists; refusing to overwrite it");
    throw WriteError(path.string() + ": cannot create: " + std::strerror(errno));
  }
  ::close(fd);
  auto file = std::make_unique<lcm::LogFile>(path.string(), "w");
  if (!file->good()) throw WriteError(path.string() + ": lcm::LogFile cannot open it for writing");
  if (file_) std::fflush(file_->getFilePtr());
  file_ = std::move(file);
  current_ = path;
  part_ = part;
  part_bytes_ = 0;
}

void LogWriter::write(const std::string& channel, int64_t utime, const void* data, std::size_t size) {
  const uint64_t event_bytes = kEventHeaderBytes + channel.size() + size;
  if (split_bytes_ > 0 && part_bytes_ > 0 && part_bytes_ + event_bytes > split_bytes_) {
    try {
      open_part(part_ + 1);
    } catch (const WriteError& e) {
      // Keep recording into the current part rather than lose every event.
      split_bytes_ = 0;
      rotation_error_ = e.what();
    }
  }
  lcm::LogEvent ev;
  ev.eventnum = 0;  // LCM numbers events itself
  ev.timestamp = utime;
  ev.channel = channel;
  ev.datalen = static_cast<int32_t>(size);
  ev.data = const_cast<void*>(data);
  if (file_->writeEvent(&ev) != 0)
    throw WriteError(current_.string() + ": write failed: " + std::strerror(errno));
  part_bytes_ += event_bytes;
  total_bytes_ += event_bytes;
  ++events_;
}

void LogWriter::flush() {
  if (std::fflush(file_->getFilePtr()) != 0)
    throw WriteError(current_.string() + ": flush failed: " + std::strerror(errno));
}

}  // namespace ssm::logger
