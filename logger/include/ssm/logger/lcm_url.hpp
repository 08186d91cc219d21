#pragma once
// The logger asks the kernel for a large UDP receive buffer: at replay
// speeds a 212 kB default holds only ~24 scans, and datagrams lost in the
// kernel are lost before any queue of ours could count them.
#include <cstddef>
#include <string>

namespace ssm::logger {

// For a udpm:// URL without recv_buf_size, returns it with
// recv_buf_size=<bytes> added; any other URL (or bytes == 0) unchanged.
// An empty URL stands for LCM's default udpm://239.255.76.67:7667.
std::string with_recv_buf_size(const std::string& url, std::size_t bytes);

}  // namespace ssm::logger
