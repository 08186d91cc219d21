#pragma once
// Writes LCM event logs through LCM's own API (lcm::LogFile), so lcm-logplayer
// and lcm-spy read them. Never overwrites: every file is created with O_EXCL.
//
// Rotation (split_bytes > 0): the files are FILE.0001, FILE.0002, ...; a new
// file starts before an event that would take the current one past
// split_bytes (each file holds whole events and at least one).
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace ssm::logger {

class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// FILE, or FILE.0001 for part 1 when splitting.
std::filesystem::path part_path(const std::filesystem::path& base, bool split, int part);

class LogWriter {
 public:
  // Creates the first file. Throws WriteError when it exists (or cannot be
  // created), naming it.
  explicit LogWriter(std::filesystem::path base, uint64_t split_bytes = 0);
  ~LogWriter();

  // Writes one event; throws WriteError when the disk refuses.
  void write(const std::string& channel, int64_t utime, const void* data, std::size_t size);
  void flush();

  const std::filesystem::path& current_path() const { return current_; }
  int parts() const { return part_; }
  uint64_t events() const { return events_; }
  uint64_t bytes() const { return total_bytes_; }  // over all parts
  // Set when a next part could not be created: splitting stopped and the
  // current part keeps growing.
  const std::string& rotation_error() const { return rotation_error_; }

 private:
  void open_part(int part);

  std::filesystem::path base_, current_;
  uint64_t split_bytes_;
  int part_ = 0;
  uint64_t part_bytes_ = 0, total_bytes_ = 0, events_ = 0;
  std::unique_ptr<lcm::LogFile> file_;
  std::string rotation_error_;
};

}  // namespace ssm::logger
