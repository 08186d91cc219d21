#include "ssm/logger/event_format.hpp"

namespace ssm::logger {

ParsedEvent parse_event(const uint8_t* p, std::size_t available) {
  ParsedEvent e;
  const std::size_t have = available < 4 ? available : 4;
  for (std::size_t i = 0; i < have; ++i) {
    if (p[i] != static_cast<uint8_t>(kEventMagic >> (24 - 8 * i))) {
      e.status = EventStatus::kBadMagic;
      e.bad_value = static_cast<int64_t>(read_big_endian(p, static_cast<int>(have)));
      return e;
    }
  }
  if (available < kEventHeaderBytes) {
    e.bytes = kEventHeaderBytes;
    return e;
  }
  const auto chan_len = static_cast<int32_t>(read_big_endian(p + 20, 4));
  const auto data_len = static_cast<int32_t>(read_big_endian(p + 24, 4));
  if (chan_len <= 0 || chan_len > kMaxChannelBytes) {
    e.status = EventStatus::kBadChannelLength;
    e.bad_value = chan_len;
    return e;
  }
  if (data_len < 0 || data_len > kMaxPayloadBytes) {
    e.status = EventStatus::kBadPayloadLength;
    e.bad_value = data_len;
    return e;
  }
  e.bytes = kEventHeaderBytes + static_cast<std::size_t>(chan_len) + static_cast<std::size_t>(data_len);
  if (e.bytes > available) return e;
  const std::string_view chan(reinterpret_cast<const char*>(p + kEventHeaderBytes),
                              static_cast<std::size_t>(chan_len));
  if (chan.find('\0') != std::string_view::npos) {
    e.status = EventStatus::kNulInChannel;
    return e;
  }
  e.status = EventStatus::kOk;
  e.eventnum = static_cast<int64_t>(read_big_endian(p + 4, 8));
  e.utime = static_cast<int64_t>(read_big_endian(p + 12, 8));
  e.channel = chan;
  e.data = p + kEventHeaderBytes + chan.size();
  e.size = static_cast<std::size_t>(data_len);
  return e;
}

std::string event_error_text(const ParsedEvent& e) {
  switch (e.status) {
    case EventStatus::kBadMagic: return "bad event magic " + hex32(static_cast<uint32_t>(e.bad_value));
    case EventStatus::kBadChannelLength: return "impossible channel length " + std::to_string(e.bad_value);
    case EventStatus::kBadPayloadLength: return "impossible payload length " + std::to_string(e.bad_value);
    case EventStatus::kNulInChannel: return "channel name contains a NUL byte";
    case EventStatus::kIncomplete: return "event cut off";
    case EventStatus::kOk: break;
  }
  return "valid event";
}

std::string event_error_message(std::string_view path, uint64_t offset, uint64_t good_events,
                                std::string_view what) {
  std::string msg(path);
  msg += ": ";
  msg += what;
  msg += " at byte offset " + std::to_string(offset);
  msg += offset == 0 ? " (not an LCM event log)"
                     : " (corrupt event after " + std::to_string(good_events) + " good events)";
  return msg;
}

}  // namespace ssm::logger
