#pragma once
// A minimal MCAP writer (mcap.dev, format version 0): the header, schemas, channels and messages
// in one unchunked data section, then the data end and a footer without a summary section, which
// every MCAP reader streams. Integers little-endian; strings and byte arrays length-prefixed.
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace voroswarm::report {

class McapWriter {
 public:
  /// Writes the magic and the header record (profile, library).
  McapWriter(std::ostream& out, std::string_view profile, std::string_view library);

  /// A schema record; returns its id (1, 2, ...).
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  /// A channel record on `topic` with the message encoding and metadata; returns its id (0, 1, ...).
  std::uint16_t add_channel(std::string_view topic, std::uint16_t schema_id, std::string_view message_encoding,
                            const std::vector<std::pair<std::string, std::string>>& metadata = {});
  /// A message record at log_time_ns (also its publish time); its sequence counts per channel.
  void add_message(std::uint16_t channel_id, std::uint64_t log_time_ns, std::string_view data);
  /// The data end, the footer and the closing magic. Nothing may be added after.
  void finish();

 private:
  void record(std::uint8_t opcode, const std::string& content);

  std::ostream& out_;
  std::uint16_t schemas_ = 0, channels_ = 0;
  std::vector<std::uint32_t> sequence_;
  bool finished_ = false;
};

}  // namespace voroswarm::report
