#include "scan_decode.hpp"

#include <cstring>

namespace ssm::tools {

namespace {

// Reads big-endian values from [p, end); `ok` turns false on a short buffer.
struct Cursor {
  const uint8_t* p;
  const uint8_t* end;
  bool ok = true;

  bool need(std::size_t n) {
    if (!ok || static_cast<std::size_t>(end - p) < n) ok = false;
    return ok;
  }
  uint64_t u64() {
    if (!need(8)) return 0;
    uint64_t v;
    std::memcpy(&v, p, 8);
    p += 8;
    return __builtin_bswap64(v);
  }
  uint32_t u32() {
    if (!need(4)) return 0;
    uint32_t v;
    std::memcpy(&v, p, 4);
    p += 4;
    return __builtin_bswap32(v);
  }
  double f64() {
    const uint64_t v = u64();
    double d;
    std::memcpy(&d, &v, 8);
    return d;
  }
  // LCM string: int32 length including the terminating NUL, then the bytes.
  bool string(std::string& out) {
    const auto len = static_cast<int32_t>(u32());
    if (!ok || len < 1 || !need(static_cast<std::size_t>(len))) return ok = false;
    out.assign(reinterpret_cast<const char*>(p), static_cast<std::size_t>(len - 1));
    p += len;
    return true;
  }
  bool floats(int32_t n, std::vector<float>& v) {
    if (n < 0 || !need(4 * static_cast<std::size_t>(n))) return ok = false;
    v.resize(static_cast<std::size_t>(n));
    auto* dst = reinterpret_cast<uint32_t*>(v.data());
    for (int32_t i = 0; i < n; ++i) {
      uint32_t w;
      std::memcpy(&w, p + 4 * i, 4);
      dst[i] = __builtin_bswap32(w);
    }
    p += 4 * static_cast<std::size_t>(n);
    return true;
  }
};

}  // namespace

int decode_scan(const uint8_t* data, std::size_t size, ssm::laser_scan_t& m) {
  Cursor c{data, data + size};
  if (static_cast<int64_t>(c.u64()) != ssm::laser_scan_t::getHash() || !c.ok) return -1;
  m.utime = static_cast<int64_t>(c.u64());
  m.device_utime = static_cast<int64_t>(c.u64());
  if (!c.string(m.scanner_id)) return -1;
  m.seq = static_cast<int32_t>(c.u32());
  m.angle_min_rad = c.f64();
  m.angle_increment_rad = c.f64();
  m.range_min_m = c.f64();
  m.range_max_m = c.f64();
  m.scan_time_s = c.f64();
  m.nranges = static_cast<int32_t>(c.u32());
  if (!c.ok || !c.floats(m.nranges, m.ranges_m)) return -1;
  m.nintensities = static_cast<int32_t>(c.u32());
  if (!c.ok || !c.floats(m.nintensities, m.intensities)) return -1;
  // The authentication trailer (docs/authentication.md): offline re-tracking reads it, never checks it.
  if (!c.string(m.sender)) return -1;
  m.sender_seq = static_cast<int64_t>(c.u64());
  m.sent_utime = static_cast<int64_t>(c.u64());
  if (!c.need(sizeof m.auth_tag)) return -1;
  std::memcpy(m.auth_tag, c.p, sizeof m.auth_tag);
  c.p += sizeof m.auth_tag;
  return static_cast<int>(c.p - data);
}

}  // namespace ssm::tools
