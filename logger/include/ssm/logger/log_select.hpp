#pragma once
// Choosing events from a log by time range and channel, via the index.
#include <cstddef>
#include <vector>

#include "ssm/logger/channel_filter.hpp"
#include "ssm/logger/log_reader.hpp"

namespace ssm::logger {

// Indices into the reader, in file order, of the events with a utime in
// [start_s, end_s] (seconds from the log's first event) on a channel the
// filter accepts.
std::vector<std::size_t> select_events(const LogReader& reader, double start_s, double end_s,
                                       const ChannelFilter& filter);

}  // namespace ssm::logger
