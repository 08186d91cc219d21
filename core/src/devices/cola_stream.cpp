#include "ssm/core/devices/cola_stream.hpp"

namespace ssm::core::inline devices::cola {

std::optional<StreamEvent> ScanStream::next() {
  // Framing faults first: they happened before the telegrams still buffered.
  if (framer_.truncated() > truncated_seen_) {
    ++truncated_seen_;
    ++c_.malformed;
    return ParseError{"truncated telegram (STX inside a telegram)"};
  }
  if (framer_.oversized() > oversized_seen_) {
    ++oversized_seen_;
    ++c_.malformed;
    return ParseError{"oversized telegram (> " + std::to_string(kMaxTelegramBytes) + " bytes) dropped"};
  }
  const auto body = framer_.next();
  if (!body) return std::nullopt;
  ++c_.telegrams;
  Parsed p = parse_telegram(*body);
  if (auto* err = std::get_if<ParseError>(&p)) {
    ++c_.malformed;
    return std::move(*err);
  }
  if (auto* other = std::get_if<OtherTelegram>(&p)) {
    ++c_.other;
    if (other->text.rfind("sFA", 0) == 0) ++c_.device_errors;
    return std::move(*other);
  }
  auto decoded = decode_scan(std::get<ScanTelegram>(p));
  if (auto* err = std::get_if<ParseError>(&decoded)) {
    ++c_.malformed;
    return std::move(*err);
  }
  ++c_.scans;
  c_.extra_echoes += std::get<DecodedScan>(decoded).extra_echoes;
  return std::move(std::get<DecodedScan>(decoded));
}

void ScanStream::reset() {
  // A partial telegram cut off by a lost connection is not the device's
  // fault: it is dropped without counting (Framer::reset keeps its counters).
  framer_.reset();
}

StreamCounters ScanStream::counters() const {
  StreamCounters c = c_;
  c.garbage_bytes = framer_.garbage_bytes();
  return c;
}

}  // namespace ssm::core::devices::cola
