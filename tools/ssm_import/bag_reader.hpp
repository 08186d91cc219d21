#pragma once
// Sequential reader of ROS 1 bags (format 2.0), with no ROS installed.
//
// A bag is "#ROSBAG V2.0\n" and then records: uint32 header_len, header
// (fields: uint32 len + "name=value", the value binary), uint32 data_len,
// data. Op codes: 0x03 bag header, 0x05 chunk (compression none or bz2; its
// data are connection and message records), 0x04 index data, 0x06 chunk info,
// 0x07 connection, 0x02 message data. The reader walks the file front to back,
// chunks in file order and each chunk's messages by record time; the index
// records are checked for shape and skipped (no seeking, so a bag that was not
// closed, index_pos 0, is still read).
//
// Every defect is a BagError naming the file and the byte offset of the
// record (for a record inside a chunk: the chunk's offset and the offset in
// its uncompressed data), never a crash or a partial success: a bag cut at
// any byte is refused (a cut at a record boundary by the bag header's
// chunk_count and the chunk-info records the index must hold).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssm::tools::rosbag {

class BagError : public std::runtime_error {
 public:
  BagError(const std::filesystem::path& file, std::uint64_t offset, const std::string& what);
  std::uint64_t offset() const { return offset_; }

 private:
  std::uint64_t offset_;
};

struct Connection {
  std::uint32_t id = 0;
  std::string topic, type, md5sum, message_definition;
};

struct BagMessage {
  const Connection* connection = nullptr;
  std::uint64_t record_time_ns = 0;     // the time rosbag recorded it (ns since epoch)
  std::span<const std::uint8_t> data;   // the serialized ROS message, valid during the callback
  std::uint64_t chunk_offset = 0;       // byte offset of its chunk in the file (for messages)
};

struct BagReadStats {
  std::uint64_t chunks = 0, messages = 0, connections = 0, index_records = 0, chunk_infos = 0;
  std::map<std::string, std::uint64_t> compressions;   // chunks per compression
};

class BagReader {
 public:
  struct Handlers {
    std::function<void(const Connection&)> on_connection;   // each connection once, before its first message
    std::function<void(const BagMessage&)> on_message;
    std::function<void(std::uint64_t done_bytes, std::uint64_t total_bytes)> on_progress;  // after each record
  };

  // Opens the file and checks the magic; throws BagError.
  explicit BagReader(std::filesystem::path file);

  // Reads the whole bag; throws BagError (and whatever a handler throws).
  BagReadStats read(const Handlers& h);

  std::uint64_t file_size() const { return size_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Record;
  bool next_record(Record& r);
  void read_chunk(const Record& r, const Handlers& h, BagReadStats& st);
  void add_connection(std::uint32_t id, const std::string& topic, std::span<const std::uint8_t> data,
                      std::uint64_t offset, const Handlers& h);
  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const;

  std::filesystem::path path_;
  std::ifstream in_;
  std::uint64_t size_ = 0, pos_ = 0;
  std::map<std::uint32_t, Connection> connections_;
  std::vector<std::uint8_t> chunk_buf_;
};

}  // namespace ssm::tools::rosbag
