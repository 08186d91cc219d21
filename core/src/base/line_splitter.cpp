#include "ssm/core/base/line_splitter.hpp"

namespace ssm::core::inline base {

std::vector<std::string> LineSplitter::feed(std::string_view bytes) {
  std::vector<std::string> lines;
  while (!bytes.empty()) {
    const std::size_t nl = bytes.find('\n');
    const std::string_view chunk = bytes.substr(0, nl);  // up to, not including, '\n'
    if (!discarding_) {
      // +1: the terminator counts towards the limit.
      if (partial_.size() + chunk.size() + 1 > max_line_bytes_) {
        partial_.clear();
        discarding_ = true;
        ++oversize_lines_;
      } else {
        partial_.append(chunk);
      }
    }
    if (nl == std::string_view::npos) break;
    if (!discarding_) lines.push_back(std::move(partial_));
    partial_.clear();
    discarding_ = false;
    bytes.remove_prefix(nl + 1);
  }
  return lines;
}

void LineSplitter::reset() {
  partial_.clear();
  discarding_ = false;
}

}  // namespace ssm::core::base
