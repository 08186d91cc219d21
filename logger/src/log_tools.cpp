#include "ssm/logger/log_tools.hpp"

#include <algorithm>
#include <cstdio>

#include "ssm/common/json_writer.hpp"
#include "ssm/logger/lcm_json.hpp"
#include "ssm/logger/lcm_types.hpp"
#include "ssm/logger/log_writer.hpp"
#include "ssm/logger/log_select.hpp"

namespace ssm::logger {

namespace json = logger::lcm_json;

namespace {
std::string type_label(const logger::lcm_schema::Registry& types, const EventView& ev) {
  const std::string name = type_name(types, ev.data, ev.size);
  if (!name.empty()) return name;
  const auto fp = json::read_fingerprint(ev.data, ev.size);
  return fp ? "unknown " + json::fingerprint_hex(*fp) : "unknown (" + std::to_string(ev.size) + " bytes)";
}
}  // namespace

LogInfo log_info(const LogReader& reader, const logger::lcm_schema::Registry& types) {
  LogInfo info;
  info.path = reader.path().string();
  info.events = reader.size();
  info.file_bytes = reader.file_bytes();
  info.truncated_tail_bytes = reader.truncated_tail_bytes();
  info.start_utime = reader.start_utime();
  info.end_utime = reader.end_utime();
  info.duration_s = reader.duration_s();
  info.monotonic = reader.monotonic();
  std::vector<ChannelInfo> ch(reader.channels().size());
  for (std::size_t i = 0; i < ch.size(); ++i) ch[i].name = reader.channels()[i];
  for (std::size_t i = 0; i < reader.size(); ++i) {
    const EventView ev = reader.event(i);
    ChannelInfo& c = ch[reader.index()[i].channel_id];
    if (c.count == 0) c.first_utime = ev.utime;
    c.last_utime = ev.utime;
    ++c.count;
    c.bytes += ev.size;
    ++c.types[type_label(types, ev)];
  }
  for (ChannelInfo& c : ch) {
    const double span_s = static_cast<double>(c.last_utime - c.first_utime) * 1e-6;
    c.rate_hz = c.count > 1 && span_s > 0 ? static_cast<double>(c.count - 1) / span_s : 0.0;
  }
  std::sort(ch.begin(), ch.end(), [](const ChannelInfo& a, const ChannelInfo& b) { return a.name < b.name; });
  info.channels = std::move(ch);
  return info;
}

void print_info(std::ostream& out, const LogInfo& info) {
  char buf[512];
  out << "file:     " << info.path << " (" << info.file_bytes << " bytes)\n";
  out << "events:   " << info.events << "\n";
  std::snprintf(buf, sizeof buf, "start:    %lld us\nend:      %lld us\nduration: %.3f s\n",
                static_cast<long long>(info.start_utime), static_cast<long long>(info.end_utime), info.duration_s);
  out << buf;
  if (info.truncated_tail_bytes)
    out << "warning:  last " << info.truncated_tail_bytes << " bytes are a cut-off event (ignored)\n";
  if (!info.monotonic) out << "warning:  event timestamps go backwards somewhere\n";
  std::size_t w = 7;
  for (const auto& c : info.channels) w = std::max(w, c.name.size());
  std::snprintf(buf, sizeof buf, "%-*s %10s %10s %14s  %s\n", static_cast<int>(w), "channel", "count", "rate_hz",
                "bytes", "type");
  out << buf;
  for (const auto& c : info.channels) {
    std::string type;
    for (const auto& [name, n] : c.types) {
      if (!type.empty()) type += ", ";
      type += name;
      if (c.types.size() > 1) type += " x" + std::to_string(n);
    }
    std::snprintf(buf, sizeof buf, "%-*s %10llu %10.2f %14llu  ", static_cast<int>(w), c.name.c_str(),
                  static_cast<unsigned long long>(c.count), c.rate_hz, static_cast<unsigned long long>(c.bytes));
    out << buf << type << "\n";
  }
}

std::string dump_event_json(const logger::lcm_schema::Registry& types, const EventView& ev, bool* ok) {
  common::Json out = {{"channel", std::string(ev.channel)}, {"utime", ev.utime}};
  const auto fp = json::read_fingerprint(ev.data, ev.size);
  const logger::lcm_schema::Struct* s = fp ? types.find_by_fingerprint(*fp) : nullptr;
  std::string error;
  if (s) {
    try {
      json::Decoded d = json::decode(types, *s, ev.data, ev.size);
      out["type"] = s->full_name();
      out["msg"] = std::move(d.msg);
      if (d.consumed != ev.size) out["trailing_bytes"] = ev.size - d.consumed;
      if (ok) *ok = d.consumed == ev.size;
      return common::json_text(out, common::JsonLayout::kCompact);
    } catch (const json::DecodeError& e) {
      error = e.what();
    }
  }
  out["type"] = s ? common::Json(s->full_name()) : common::Json(nullptr);
  out["size"] = ev.size;
  out["fingerprint"] = fp ? common::Json(json::fingerprint_hex(*fp)) : common::Json(nullptr);
  if (!error.empty()) out["error"] = error;
  if (ok) *ok = false;
  return common::json_text(out, common::JsonLayout::kCompact);
}

DumpStats dump_log(std::ostream& out, const LogReader& reader, const logger::lcm_schema::Registry& types,
                   const ChannelFilter& filter, double start_s, double end_s) {
  DumpStats st;
  for (const std::size_t i : select_events(reader, start_s, end_s, filter)) {
    const EventView ev = reader.event(i);
    bool ok = true;
    out << dump_event_json(types, ev, &ok) << '\n';
    ++st.events;
    if (!ok) {
      const auto fp = json::read_fingerprint(ev.data, ev.size);
      if (fp && types.find_by_fingerprint(*fp)) ++st.errors; else ++st.unknown;
    }
  }
  return st;
}

uint64_t cut_log(const LogReader& reader, double start_s, double end_s, const std::filesystem::path& out,
                 const ChannelFilter& filter) {
  LogWriter writer(out);
  uint64_t n = 0;
  for (const std::size_t i : select_events(reader, start_s, end_s, filter)) {
    const EventView ev = reader.event(i);
    writer.write(std::string(ev.channel), ev.utime, ev.data, ev.size);
    ++n;
  }
  writer.flush();
  return n;
}

uint64_t payload_digest(const uint8_t* data, std::size_t size) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= data[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

uint64_t digest_log(std::ostream& out, const LogReader& reader, const ChannelFilter& filter) {
  uint64_t n = 0;
  for (std::size_t i = 0; i < reader.size(); ++i) {
    const EventView ev = reader.event(i);
    if (!filter.accepts(ev.channel)) continue;
    out << ev.channel << ' ' << ev.size << ' ' << json::fingerprint_hex(payload_digest(ev.data, ev.size)).substr(2)
        << '\n';
    ++n;
  }
  return n;
}

}  // namespace ssm::logger
