#include "ssm/logger/lcm_url.hpp"

namespace ssm::logger {

std::string with_recv_buf_size(const std::string& url, std::size_t bytes) {
  if (bytes == 0) return url;
  std::string u = url.empty() ? "udpm://239.255.76.67:7667" : url;
  if (u.rfind("udpm://", 0) != 0 || u.find("recv_buf_size=") != std::string::npos) return url;
  u += (u.find('?') == std::string::npos ? "?" : "&");
  return u + "recv_buf_size=" + std::to_string(bytes);
}

}  // namespace ssm::logger
