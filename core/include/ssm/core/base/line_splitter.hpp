#pragma once
// Splits a byte stream (TCP reads) into '\n'-terminated lines. A line may come
// split across reads, several may come in one read. The buffer is bounded: a
// line longer than the limit (terminator included) is discarded up to its
// '\n' and counted, so a peer that never sends '\n' cannot grow memory.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ssm::core::inline base {

class LineSplitter {
 public:
  explicit LineSplitter(std::size_t max_line_bytes) : max_line_bytes_(max_line_bytes) {}

  // Appends bytes; returns the complete lines they finish, without '\n'
  // (a '\r' before it is kept; the line parser drops it).
  std::vector<std::string> feed(std::string_view bytes);

  // Forgets a partial line (e.g. on reconnect).
  void reset();

  std::uint64_t oversize_lines() const { return oversize_lines_; }
  std::size_t buffered_bytes() const { return partial_.size(); }

 private:
  std::size_t max_line_bytes_;
  std::string partial_;
  bool discarding_ = false;  // inside an oversize line, until its '\n'
  std::uint64_t oversize_lines_ = 0;
};

}  // namespace ssm::core::base
