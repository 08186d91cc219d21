#include "bag_reader.hpp"

#include <bzlib.h>

#include <algorithm>
#include <cstring>
#include <optional>

namespace ssm::tools::rosbag {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicBytes = sizeof(kMagic) - 1;
constexpr std::uint32_t kMaxHeaderBytes = 1u << 20;      // real headers are < 1 KB
constexpr std::uint32_t kMaxChunkBytes = 1u << 30;       // uncompressed; rosbag writes 768 KB chunks

enum Op : std::uint8_t {
  kMessage = 0x02, kBagHeader = 0x03, kIndexData = 0x04, kChunk = 0x05, kChunkInfo = 0x06, kConnection = 0x07
};

std::uint32_t le32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
}
std::uint64_t le64(const std::uint8_t* p) { return le32(p) | std::uint64_t{le32(p + 4)} << 32; }

using Fields = std::map<std::string, std::string>;

// The name=value fields of a record header (or of a connection record's data).
// Returns an error text, empty when well formed.
std::string parse_fields(std::span<const std::uint8_t> b, Fields& out) {
  std::size_t p = 0;
  while (p < b.size()) {
    if (b.size() - p < 4) return "header field length cut off";
    const std::uint32_t len = le32(b.data() + p);
    p += 4;
    if (len > b.size() - p) return "header field of " + std::to_string(len) + " bytes overruns the header";
    const auto* f = reinterpret_cast<const char*>(b.data() + p);
    const auto* eq = static_cast<const char*>(std::memchr(f, '=', len));
    if (eq == nullptr) return "header field without '='";
    out.emplace(std::string(f, eq), std::string(eq + 1, f + len));
    p += len;
  }
  return {};
}

std::optional<std::uint32_t> field32(const Fields& f, const std::string& name) {
  const auto it = f.find(name);
  if (it == f.end() || it->second.size() != 4) return std::nullopt;
  return le32(reinterpret_cast<const std::uint8_t*>(it->second.data()));
}
std::optional<std::uint64_t> field64(const Fields& f, const std::string& name) {
  const auto it = f.find(name);
  if (it == f.end() || it->second.size() != 8) return std::nullopt;
  return le64(reinterpret_cast<const std::uint8_t*>(it->second.data()));
}
// ROS time: uint32 sec, uint32 nsec.
std::optional<std::uint64_t> field_time_ns(const Fields& f, const std::string& name) {
  const auto it = f.find(name);
  if (it == f.end() || it->second.size() != 8) return std::nullopt;
  const auto* p = reinterpret_cast<const std::uint8_t*>(it->second.data());
  return std::uint64_t{le32(p)} * 1'000'000'000u + le32(p + 4);
}

}  // namespace

BagError::BagError(const std::filesystem::path& file, std::uint64_t offset, const std::string& what)
    : std::runtime_error(file.string() + ": byte " + std::to_string(offset) + ": " + what), offset_(offset) {}

struct BagReader::Record {
  std::uint64_t offset = 0;
  Fields fields;
  std::uint8_t op = 0;
  std::vector<std::uint8_t> data;
};

BagReader::BagReader(std::filesystem::path file) : path_(std::move(file)) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path_, ec)) throw BagError(path_, 0, "not a regular file (or missing)");
  in_.open(path_, std::ios::binary);
  if (!in_) throw BagError(path_, 0, "cannot open");
  in_.seekg(0, std::ios::end);
  size_ = static_cast<std::uint64_t>(in_.tellg());
  in_.seekg(0);
  char magic[kMagicBytes] = {};
  in_.read(magic, kMagicBytes);
  const auto got = static_cast<std::size_t>(in_.gcount());
  const std::string head(magic, got);
  if (head.rfind("#ROSBAG V", 0) == 0 && head != std::string(kMagic, kMagicBytes) && got == kMagicBytes)
    fail(0, "bag format '" + head.substr(1, head.size() - 2) + "' is not supported (only ROSBAG V2.0; "
            "convert older bags with `rosbag fix`)");
  if (got < kMagicBytes && std::string(kMagic, got) == head) fail(got, "truncated in the '#ROSBAG V2.0' magic");
  if (head != std::string(kMagic, kMagicBytes)) fail(0, "not a ROS bag (no '#ROSBAG V2.0' magic)");
  pos_ = kMagicBytes;
}

void BagReader::fail(std::uint64_t offset, const std::string& what) const { throw BagError(path_, offset, what); }

// Reads the record at pos_; false at the end of the file.
bool BagReader::next_record(Record& r) {
  if (pos_ == size_) return false;
  r.offset = pos_;
  const auto need = [&](std::uint64_t n, const char* what) {
    if (size_ - pos_ < n)
      fail(r.offset, std::string("truncated: the record's ") + what + " needs " + std::to_string(n) +
                         " bytes at byte " + std::to_string(pos_) + ", the file ends at " + std::to_string(size_));
  };
  std::uint8_t len4[4];
  need(4, "header length");
  in_.read(reinterpret_cast<char*>(len4), 4);
  const std::uint32_t header_len = le32(len4);
  pos_ += 4;
  if (header_len > kMaxHeaderBytes)
    fail(r.offset, "record header of " + std::to_string(header_len) + " bytes (garbage? headers are < " +
                       std::to_string(kMaxHeaderBytes) + ")");
  need(header_len, "header");
  std::vector<std::uint8_t> header(header_len);
  in_.read(reinterpret_cast<char*>(header.data()), header_len);
  pos_ += header_len;
  r.fields.clear();
  if (const auto err = parse_fields(header, r.fields); !err.empty()) fail(r.offset, err + " (garbage?)");
  const auto op = r.fields.find("op");
  if (op == r.fields.end() || op->second.size() != 1) fail(r.offset, "record without a one-byte 'op' field");
  r.op = static_cast<std::uint8_t>(op->second[0]);
  need(4, "data length");
  in_.read(reinterpret_cast<char*>(len4), 4);
  const std::uint32_t data_len = le32(len4);
  pos_ += 4;
  need(data_len, "data");
  r.data.resize(data_len);
  in_.read(reinterpret_cast<char*>(r.data.data()), data_len);
  pos_ += data_len;
  if (!in_) fail(r.offset, "read error");
  return true;
}

void BagReader::add_connection(std::uint32_t id, const std::string& topic, std::span<const std::uint8_t> data,
                               std::uint64_t offset, const Handlers& h) {
  if (connections_.contains(id)) return;   // the index section repeats every connection
  Fields f;
  if (const auto err = parse_fields(data, f); !err.empty()) fail(offset, "connection " + std::to_string(id) + ": " + err);
  Connection c;
  c.id = id;
  c.topic = topic;
  c.type = f["type"];
  c.md5sum = f["md5sum"];
  c.message_definition = f["message_definition"];
  if (c.type.empty()) fail(offset, "connection " + std::to_string(id) + " (" + topic + ") without a type");
  const auto& stored = connections_.emplace(id, std::move(c)).first->second;
  if (h.on_connection) h.on_connection(stored);
}

void BagReader::read_chunk(const Record& r, const Handlers& h, BagReadStats& st) {
  const auto comp = r.fields.find("compression");
  const auto size = field32(r.fields, "size");
  if (comp == r.fields.end() || !size) fail(r.offset, "chunk without 'compression' and 'size'");
  if (*size > kMaxChunkBytes) fail(r.offset, "chunk of " + std::to_string(*size) + " uncompressed bytes");
  const std::string where = "chunk at byte " + std::to_string(r.offset);
  if (comp->second == "none") {
    if (r.data.size() != *size)
      fail(r.offset, where + ": uncompressed chunk holds " + std::to_string(r.data.size()) + " bytes, its header says " +
                         std::to_string(*size));
    chunk_buf_ = r.data;
  } else if (comp->second == "bz2") {
    chunk_buf_.resize(*size);
    unsigned int out_len = *size;
    // Bounded by the header's size: a chunk that inflates beyond it is refused.
    const int rc = BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(chunk_buf_.data()), &out_len,
                                              reinterpret_cast<char*>(const_cast<std::uint8_t*>(r.data.data())),
                                              static_cast<unsigned int>(r.data.size()), 0, 0);
    if (rc != BZ_OK) fail(r.offset, where + ": bz2 data do not decompress (libbz2 error " + std::to_string(rc) + ")");
    if (out_len != *size)
      fail(r.offset, where + ": bz2 data decompress to " + std::to_string(out_len) + " bytes, its header says " +
                         std::to_string(*size));
  } else if (comp->second == "lz4") {
    fail(r.offset, where + ": lz4 compression is not supported; convert the bag first: "
                           "`rosbag decompress BAG` (or `rosbag compress --bz2 BAG`)");
  } else {
    fail(r.offset, where + ": unknown compression '" + comp->second + "' (none and bz2 are read)");
  }
  ++st.chunks;
  ++st.compressions[comp->second];

  struct Pending {
    std::uint32_t conn;
    std::uint64_t time_ns;
    std::span<const std::uint8_t> data;
  };
  std::vector<Pending> msgs;
  const std::span<const std::uint8_t> buf(chunk_buf_);
  std::size_t p = 0;
  while (p < buf.size()) {
    const std::uint64_t at = p;
    const auto inner_fail = [&](const std::string& what) {
      fail(r.offset, where + ", record at byte " + std::to_string(at) + " of its data: " + what);
    };
    if (buf.size() - p < 4) inner_fail("header length cut off");
    const std::uint32_t hl = le32(buf.data() + p);
    p += 4;
    if (hl > buf.size() - p) inner_fail("header overruns the chunk");
    Fields f;
    if (const auto err = parse_fields(buf.subspan(p, hl), f); !err.empty()) inner_fail(err);
    p += hl;
    if (buf.size() - p < 4) inner_fail("data length cut off");
    const std::uint32_t dl = le32(buf.data() + p);
    p += 4;
    if (dl > buf.size() - p) inner_fail("data overrun the chunk");
    const auto data = buf.subspan(p, dl);
    p += dl;
    const auto op = f.find("op");
    const auto conn = field32(f, "conn");
    if (op == f.end() || op->second.size() != 1 || !conn) inner_fail("record without 'op' and 'conn'");
    if (op->second[0] == kConnection) {
      const auto topic = f.find("topic");
      if (topic == f.end()) inner_fail("connection without a topic");
      add_connection(*conn, topic->second, data, r.offset, h);
    } else if (op->second[0] == kMessage) {
      const auto t = field_time_ns(f, "time");
      if (!t) inner_fail("message without a time");
      if (!connections_.contains(*conn)) inner_fail("message on unknown connection " + std::to_string(*conn));
      msgs.push_back({*conn, *t, data});
    } else {
      inner_fail("unexpected op " + std::to_string(op->second[0]) + " inside a chunk");
    }
  }
  std::stable_sort(msgs.begin(), msgs.end(), [](const Pending& a, const Pending& b) { return a.time_ns < b.time_ns; });
  for (const auto& m : msgs) {
    ++st.messages;
    if (h.on_message) h.on_message({&connections_.at(m.conn), m.time_ns, m.data, r.offset});
  }
}

BagReadStats BagReader::read(const Handlers& h) {
  BagReadStats st;
  Record r;
  std::optional<std::uint32_t> chunk_count;
  std::uint64_t index_pos = 0;
  bool header_seen = false;
  while (next_record(r)) {
    if (!header_seen && r.op != kBagHeader) fail(r.offset, "the first record is not the bag header (op 0x03)");
    switch (r.op) {
      case kBagHeader: {
        if (header_seen) fail(r.offset, "a second bag header");
        header_seen = true;
        const auto ip = field64(r.fields, "index_pos");
        chunk_count = field32(r.fields, "chunk_count");
        if (!ip || !chunk_count) fail(r.offset, "bag header without index_pos and chunk_count");
        index_pos = *ip;
        break;
      }
      case kChunk:
        if (index_pos != 0 && r.offset >= index_pos) fail(r.offset, "chunk inside the index section");
        read_chunk(r, h, st);
        break;
      case kConnection: {
        const auto conn = field32(r.fields, "conn");
        const auto topic = r.fields.find("topic");
        if (!conn || topic == r.fields.end()) fail(r.offset, "connection record without conn and topic");
        add_connection(*conn, topic->second, r.data, r.offset, h);
        break;
      }
      case kIndexData:
        if (!field32(r.fields, "conn") || !field32(r.fields, "count")) fail(r.offset, "index record without conn/count");
        ++st.index_records;
        break;
      case kChunkInfo:
        if (!field64(r.fields, "chunk_pos") || !field32(r.fields, "count"))
          fail(r.offset, "chunk-info record without chunk_pos/count");
        ++st.chunk_infos;
        break;
      case kMessage:
        fail(r.offset, "message record outside a chunk (unsupported)");
      default:
        fail(r.offset, "unknown record op " + std::to_string(r.op) + " (garbage?)");
    }
    if (h.on_progress) h.on_progress(pos_, size_);
  }
  if (!header_seen) fail(pos_, "truncated: no bag header");
  if (index_pos != 0) {
    // A closed bag: the chunks and their chunk-info records must all be there.
    if (index_pos > size_)
      fail(size_, "truncated: the file ends here, the bag header puts the index at byte " + std::to_string(index_pos));
    if (st.chunks != *chunk_count)
      fail(size_, "truncated: " + std::to_string(st.chunks) + " of the bag header's " + std::to_string(*chunk_count) +
                      " chunks");
    if (st.chunk_infos != *chunk_count)
      fail(size_, "truncated: " + std::to_string(st.chunk_infos) + " of " + std::to_string(*chunk_count) +
                      " chunk-info records in the index");
  }
  st.connections = connections_.size();
  return st;
}

}  // namespace ssm::tools::rosbag
