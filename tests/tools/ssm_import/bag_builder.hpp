#pragma once
// A tiny ROS 1 bag (format 2.0) writer for the ssm_import tests: the layout
// rosbag writes (bag header padded to 4096 bytes, chunks of connection and
// message records each followed by its index records, then the connections
// and chunk-info records at index_pos), with chunks uncompressed, bz2 or
// labelled lz4. Plus the serializers of the messages the tests put in it.
#include <bzlib.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ssm::test::bag {

using Bytes = std::vector<std::uint8_t>;

inline void put32(Bytes& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
inline void put64(Bytes& b, std::uint64_t v) {
  put32(b, static_cast<std::uint32_t>(v));
  put32(b, static_cast<std::uint32_t>(v >> 32));
}
template <class T>
void put(Bytes& b, T v) {
  std::uint8_t raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));
  b.insert(b.end(), raw, raw + sizeof(T));
}
inline void put_string(Bytes& b, const std::string& s) {
  put32(b, static_cast<std::uint32_t>(s.size()));
  b.insert(b.end(), s.begin(), s.end());
}
inline std::string raw32(std::uint32_t v) {
  Bytes b;
  put32(b, v);
  return {b.begin(), b.end()};
}
inline std::string raw64(std::uint64_t v) {
  Bytes b;
  put64(b, v);
  return {b.begin(), b.end()};
}
// ROS time of t_ns as its 8 header bytes (sec, nsec).
inline std::string raw_time(std::uint64_t t_ns) {
  return raw32(static_cast<std::uint32_t>(t_ns / 1'000'000'000u)) + raw32(static_cast<std::uint32_t>(t_ns % 1'000'000'000u));
}

using Fields = std::vector<std::pair<std::string, std::string>>;

inline Bytes fields_bytes(const Fields& f) {
  Bytes b;
  for (const auto& [k, v] : f) put_string(b, k + "=" + v);
  return b;
}
inline void record(Bytes& out, const Fields& header, const Bytes& data) {
  const auto h = fields_bytes(header);
  put32(out, static_cast<std::uint32_t>(h.size()));
  out.insert(out.end(), h.begin(), h.end());
  put32(out, static_cast<std::uint32_t>(data.size()));
  out.insert(out.end(), data.begin(), data.end());
}
inline std::string op(std::uint8_t o) { return std::string(1, static_cast<char>(o)); }

struct Conn {
  std::uint32_t id;
  std::string topic, type, md5sum, definition;
};

class BagBuilder {
 public:
  enum class Compression { kNone, kBz2, kLz4 };

  // Starts a chunk; connections first used in it get their record in it.
  void begin_chunk(Compression c) {
    chunk_ = {};
    chunk_.compression = c;
  }
  void message(const Conn& c, std::uint64_t t_ns, const Bytes& data) {
    if (!known_.contains(c.id)) {
      known_[c.id] = c;
      record(chunk_.data, {{"op", op(7)}, {"conn", raw32(c.id)}, {"topic", c.topic}},
             fields_bytes({{"topic", c.topic}, {"type", c.type}, {"md5sum", c.md5sum}, {"message_definition", c.definition}}));
    }
    chunk_.index[c.id].push_back({t_ns, static_cast<std::uint32_t>(chunk_.data.size())});
    chunk_.start = chunk_.count == 0 ? t_ns : std::min(chunk_.start, t_ns);
    chunk_.end = std::max(chunk_.end, t_ns);
    ++chunk_.count;
    record(chunk_.data, {{"op", op(2)}, {"conn", raw32(c.id)}, {"time", raw_time(t_ns)}}, data);
  }
  void end_chunk() {
    Bytes stored = chunk_.data;
    std::string name = "none";
    if (chunk_.compression == Compression::kBz2) {
      name = "bz2";
      stored.resize(chunk_.data.size() + chunk_.data.size() / 100 + 600);
      unsigned int n = static_cast<unsigned int>(stored.size());
      if (BZ2_bzBuffToBuffCompress(reinterpret_cast<char*>(stored.data()), &n,
                                   reinterpret_cast<char*>(chunk_.data.data()),
                                   static_cast<unsigned int>(chunk_.data.size()), 9, 0, 0) != BZ_OK)
        throw std::runtime_error("bz2 compression failed");
      stored.resize(n);
    } else if (chunk_.compression == Compression::kLz4) {
      name = "lz4";   // the bytes are not lz4: the reader must refuse by the label alone
    }
    ChunkInfo info{chunk_offset(), chunk_.start, chunk_.end, {}};
    record(body_, {{"op", op(5)}, {"compression", name}, {"size", raw32(static_cast<std::uint32_t>(chunk_.data.size()))}},
           stored);
    for (const auto& [conn, entries] : chunk_.index) {
      Bytes d;
      for (const auto& [t, off] : entries) {
        const auto rt = raw_time(t);
        d.insert(d.end(), rt.begin(), rt.end());
        put32(d, off);
      }
      record(body_, {{"op", op(4)}, {"ver", raw32(1)}, {"conn", raw32(conn)}, {"count", raw32(static_cast<std::uint32_t>(entries.size()))}}, d);
      info.counts.emplace_back(conn, static_cast<std::uint32_t>(entries.size()));
    }
    infos_.push_back(info);
  }

  // The whole file: magic, bag header (padded to 4096 bytes), chunks, index section.
  Bytes finish() const {
    Bytes out;
    const std::string magic = "#ROSBAG V2.0\n";
    out.insert(out.end(), magic.begin(), magic.end());
    const std::uint64_t index_pos = kHeaderEnd + body_.size();
    const Fields hf{{"op", op(3)}, {"index_pos", raw64(index_pos)}, {"conn_count", raw32(static_cast<std::uint32_t>(known_.size()))},
                    {"chunk_count", raw32(static_cast<std::uint32_t>(infos_.size()))}};
    const auto h = fields_bytes(hf);
    record(out, hf, Bytes(kHeaderEnd - magic.size() - 8 - h.size(), ' '));
    out.insert(out.end(), body_.begin(), body_.end());
    for (const auto& [id, c] : known_)
      record(out, {{"op", op(7)}, {"conn", raw32(id)}, {"topic", c.topic}},
             fields_bytes({{"topic", c.topic}, {"type", c.type}, {"md5sum", c.md5sum}, {"message_definition", c.definition}}));
    for (const auto& i : infos_) {
      Bytes d;
      for (const auto& [conn, n] : i.counts) put32(d, conn), put32(d, n);
      record(out, {{"op", op(6)}, {"ver", raw32(1)}, {"chunk_pos", raw64(i.pos)}, {"start_time", raw_time(i.start)},
                   {"end_time", raw_time(i.end)}, {"count", raw32(static_cast<std::uint32_t>(i.counts.size()))}}, d);
    }
    return out;
  }

  // Byte offsets of the records written so far (for cuts at record boundaries).
  std::uint64_t body_end() const { return kHeaderEnd + body_.size(); }

 private:
  static constexpr std::size_t kHeaderEnd = 4096 + 13;   // magic + the padded bag-header record
  std::uint64_t chunk_offset() const { return kHeaderEnd + body_.size(); }
  struct Chunk {
    Compression compression = Compression::kNone;
    Bytes data;
    std::map<std::uint32_t, std::vector<std::pair<std::uint64_t, std::uint32_t>>> index;
    std::uint64_t start = 0, end = 0;
    std::uint32_t count = 0;
  };
  struct ChunkInfo {
    std::uint64_t pos, start, end;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> counts;
  };
  Chunk chunk_;
  Bytes body_;
  std::map<std::uint32_t, Conn> known_;
  std::vector<ChunkInfo> infos_;
};

// ---- message serializers ----

inline void header(Bytes& b, std::uint32_t seq, std::uint64_t stamp_ns, const std::string& frame) {
  put32(b, seq);
  put32(b, static_cast<std::uint32_t>(stamp_ns / 1'000'000'000u));
  put32(b, static_cast<std::uint32_t>(stamp_ns % 1'000'000'000u));
  put_string(b, frame);
}

struct Scan {
  std::uint32_t seq = 0;
  std::uint64_t stamp_ns = 0;
  float angle_min = 0, angle_max = 0, angle_increment = 0, time_increment = 0, scan_time = 0, range_min = 0,
        range_max = 0;
  std::vector<float> ranges, intensities;
};
inline Bytes laser_scan(const Scan& s) {
  Bytes b;
  header(b, s.seq, s.stamp_ns, "laser");
  for (float v : {s.angle_min, s.angle_max, s.angle_increment, s.time_increment, s.scan_time, s.range_min, s.range_max})
    put(b, v);
  put32(b, static_cast<std::uint32_t>(s.ranges.size()));
  for (float v : s.ranges) put(b, v);
  put32(b, static_cast<std::uint32_t>(s.intensities.size()));
  for (float v : s.intensities) put(b, v);
  return b;
}
inline void pose(Bytes& b, double x, double y, double qz = 0, double qw = 1) {
  for (double v : {x, y, 0.0, 0.0, 0.0, qz, qw}) put(b, v);
}
inline Bytes person(std::uint32_t id, double x, double y) {
  Bytes b;
  pose(b, x, y);
  put32(b, id);
  return b;
}
inline Bytes odometry(std::uint64_t stamp_ns, double x, double y, double qz, double qw) {
  Bytes b;
  header(b, 0, stamp_ns, "odom");
  put_string(b, "base_link");
  pose(b, x, y, qz, qw);
  for (int i = 0; i < 36 + 6 + 36; ++i) put(b, 0.0);
  return b;
}

struct Tf {
  std::string parent, child;
  double x, y;   // no rotation
};
inline Bytes tf_message(const std::vector<Tf>& tfs) {
  Bytes b;
  put32(b, static_cast<std::uint32_t>(tfs.size()));
  for (const auto& t : tfs) {
    header(b, 0, 0, t.parent);
    put_string(b, t.child);
    pose(b, t.x, t.y);
  }
  return b;
}

}  // namespace ssm::test::bag
