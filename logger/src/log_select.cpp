#include "ssm/logger/log_select.hpp"

namespace ssm::logger {

std::vector<std::size_t> select_events(const LogReader& reader, double start_s, double end_s,
                                       const ChannelFilter& filter) {
  std::vector<std::size_t> out;
  if (reader.empty()) return out;
  const int64_t t_start = reader.utime_at(start_s);
  const int64_t t_end = reader.utime_at(end_s);
  const auto& index = reader.index();
  // On a monotonic log the index gives the first event directly; otherwise
  // every event is checked against the range.
  std::size_t i = reader.monotonic() ? reader.lower_bound(t_start) : 0;
  std::vector<int8_t> accepted(reader.channels().size(), -1);
  for (; i < index.size(); ++i) {
    const IndexEntry& e = index[i];
    if (e.utime > t_end) {
      if (reader.monotonic()) break;
      continue;
    }
    if (e.utime < t_start) continue;
    int8_t& ok = accepted[e.channel_id];
    if (ok < 0) ok = filter.accepts(reader.channels()[e.channel_id]) ? 1 : 0;
    if (ok) out.push_back(i);
  }
  return out;
}

}  // namespace ssm::logger
