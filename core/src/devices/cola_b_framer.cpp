#include <algorithm>

#include "ssm/core/devices/cola_b.hpp"

namespace ssm::core::inline devices::colab {

namespace {

// Longest prefix of the marker that ends `buf` (a marker split across reads).
std::size_t partial_marker_at_end(std::string_view buf) {
  for (std::size_t k = std::min(kMarker.size() - 1, buf.size()); k > 0; --k)
    if (buf.substr(buf.size() - k) == kMarker.substr(0, k)) return k;
  return 0;
}

std::uint32_t be32(std::string_view b) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<std::uint8_t>(b[i]);
  return v;
}

}  // namespace

void Framer::feed(std::string_view bytes) {
  // Never buffer more than one largest frame: take the input in slices.
  constexpr std::size_t kMaxFrame = kHeaderBytes + kMaxPayloadBytes + 1;
  while (!bytes.empty()) {
    const std::size_t room = kMaxFrame - std::min(buf_.size(), kMaxFrame);
    const std::size_t n = std::max<std::size_t>(1, std::min(room, bytes.size()));
    buf_.append(bytes.substr(0, n));
    bytes.remove_prefix(n);
    scan();
  }
}

void Framer::scan() {
  std::size_t head = 0;
  while (true) {
    const std::string_view rest = std::string_view(buf_).substr(head);
    const std::size_t at = rest.find(kMarker);
    if (at == std::string_view::npos) {
      const std::size_t keep = partial_marker_at_end(rest);
      garbage_bytes_ += rest.size() - keep;
      head += rest.size() - keep;
      break;
    }
    garbage_bytes_ += at;
    head += at;
    const std::string_view f = std::string_view(buf_).substr(head);
    // A legal length's first byte is 0 (kMaxPayloadBytes < 2^24): a fifth
    // 0x02 means the marker starts one byte later (a stray 0x02 before it).
    if (f.size() > kMarker.size() && f[kMarker.size()] == kMarker[0]) {
      ++garbage_bytes_;
      ++head;
      continue;
    }
    if (f.size() < kHeaderBytes) break;  // wait for the length
    const std::uint32_t len = be32(f.substr(4));
    // A bad header or checksum drops one marker byte only: a real frame may
    // start inside the bytes it claimed.
    if (len < kMinPayloadBytes || len > kMaxPayloadBytes) {
      const bool low = len < kMinPayloadBytes;
      ++(low ? bad_lengths_ : oversized_);
      ready_.emplace_back(FrameError{"payload length " + std::to_string(len) +
                                     (low ? " below the minimum " + std::to_string(kMinPayloadBytes)
                                          : " exceeds the limit " + std::to_string(kMaxPayloadBytes))});
      ++garbage_bytes_;
      ++head;
      continue;
    }
    if (f.size() < kHeaderBytes + len + 1) break;  // wait for the rest
    const std::string_view payload = f.substr(kHeaderBytes, len);
    const auto sum = static_cast<std::uint8_t>(f[kHeaderBytes + len]);
    if (checksum(payload) != sum) {
      ++bad_checksums_;
      ready_.emplace_back(FrameError{"checksum mismatch (length " + std::to_string(len) + ")"});
      ++garbage_bytes_;
      ++head;
      continue;
    }
    ready_.emplace_back(std::string(payload));
    head += kHeaderBytes + len + 1;
  }
  buf_.erase(0, head);
}

std::optional<FrameEvent> Framer::next() {
  if (ready_.empty()) return std::nullopt;
  FrameEvent ev = std::move(ready_.front());
  ready_.pop_front();
  return ev;
}

void Framer::reset() {
  buf_.clear();
  ready_.clear();
}

}  // namespace ssm::core::devices::colab
