#pragma once
// The LCM event-log format (what lcm-logger and lcm::LogFile write) and the
// one place its rules are checked: parse_event() validates the event at a
// buffer position, for LogStream (log_reader.hpp: read in chunks, or the
// whole file mapped for LogReader's index). It neither copies nor allocates;
// only describing an error builds a string. LogWriter writes this format.
//
// On disk, per event (all integers big-endian):
//   magic u32 = 0xEDA1DA01, eventnum i64, utime i64, channel length i32,
//   payload length i32, channel bytes (no NUL), payload bytes.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace ssm::logger {

inline constexpr uint32_t kEventMagic = 0xEDA1DA01;
inline constexpr std::size_t kEventHeaderBytes = 4 + 8 + 8 + 4 + 4;
inline constexpr int32_t kMaxChannelBytes = 1024;         // LCM allows 63; be lenient
inline constexpr int64_t kMaxPayloadBytes = 1LL << 30;    // larger is corruption, not data

// The header's big-endian integers; a magic or length shown in an error.
inline uint64_t read_big_endian(const uint8_t* p, int n) {
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}
inline std::string hex32(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

enum class EventStatus : uint8_t {
  kOk,                 // the whole event is present and valid
  kIncomplete,         // valid as far as present; `bytes` are needed (a cut-off event at a file's end)
  kBadMagic,           // `bad_value`: the magic bytes present (fewer than 4 at a file's end)
  kBadChannelLength,   // `bad_value`: the length read
  kBadPayloadLength,   // `bad_value`: the length read
  kNulInChannel,
};

struct ParsedEvent {
  EventStatus status = EventStatus::kIncomplete;
  // kOk: the event's size (header + channel + payload), i.e. where the next
  // event starts. kIncomplete: the bytes the event needs to be judged whole
  // (kEventHeaderBytes while the header itself is cut off).
  std::size_t bytes = 0;
  int64_t eventnum = 0;        // kOk only
  int64_t utime = 0;           // kOk only
  std::string_view channel;    // kOk only; in the buffer
  const uint8_t* data = nullptr;   // kOk only; the payload, in the buffer
  std::size_t size = 0;        // payload bytes (kOk only)
  int64_t bad_value = 0;       // see EventStatus
  bool ok() const { return status == EventStatus::kOk; }
  bool error() const { return status != EventStatus::kOk && status != EventStatus::kIncomplete; }
};

// Validates the event whose header starts at p, of which `available` bytes
// are in memory. The magic is checked on whatever part of it is present, so
// a short file of garbage is an error rather than a cut-off event; lengths
// are checked once the header is whole, the channel name once the event is.
ParsedEvent parse_event(const uint8_t* p, std::size_t available);

// "bad event magic 0x...", "impossible channel length N", ... for an error status.
std::string event_error_text(const ParsedEvent& e);
// The whole error for a bad event at file offset `offset` after `good_events`
// valid ones: "<path>: <text> at byte offset N (not an LCM event log)" or
// "... (corrupt event after K good events)". The one wording of every log reader.
std::string event_error_message(std::string_view path, uint64_t offset, uint64_t good_events,
                                std::string_view what);
inline std::string event_error_message(std::string_view path, uint64_t offset, uint64_t good_events,
                                       const ParsedEvent& e) {
  return event_error_message(path, offset, good_events, event_error_text(e));
}

}  // namespace ssm::logger
