#include "voroswarm/report/mcap_writer.hpp"

#include <stdexcept>

namespace voroswarm::report {
namespace {

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : std::uint8_t { kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kDataEnd = 0x0F };

template <class Int>
void put(std::string& out, Int v) {
  for (std::size_t k = 0; k < sizeof(Int); ++k) out.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * k)) & 0xFF));
}

void put_string(std::string& out, std::string_view s) {
  put(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}

}  // namespace

McapWriter::McapWriter(std::ostream& out, std::string_view profile, std::string_view library) : out_(out) {
  out_.write(kMagic, sizeof kMagic);
  std::string content;
  put_string(content, profile);
  put_string(content, library);
  record(kHeader, content);
}

void McapWriter::record(std::uint8_t opcode, const std::string& content) {
  if (finished_) throw std::logic_error("McapWriter: record after finish()");
  std::string head;
  head.push_back(static_cast<char>(opcode));
  put(head, static_cast<std::uint64_t>(content.size()));
  out_.write(head.data(), static_cast<std::streamsize>(head.size()));
  out_.write(content.data(), static_cast<std::streamsize>(content.size()));
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding, std::string_view data) {
  const std::uint16_t id = ++schemas_;  // 0 is reserved: "no schema"
  std::string content;
  put(content, id);
  put_string(content, name);
  put_string(content, encoding);
  put_string(content, data);
  record(kSchema, content);
  return id;
}

std::uint16_t McapWriter::add_channel(std::string_view topic, std::uint16_t schema_id, std::string_view message_encoding,
                                      const std::vector<std::pair<std::string, std::string>>& metadata) {
  const std::uint16_t id = channels_++;
  std::string content, map;
  put(content, id);
  put(content, schema_id);
  put_string(content, topic);
  put_string(content, message_encoding);
  for (const auto& [key, value] : metadata) put_string(map, key), put_string(map, value);
  put_string(content, map);  // a map: its byte length, then the pairs
  record(kChannel, content);
  sequence_.push_back(0);
  return id;
}

void McapWriter::add_message(std::uint16_t channel_id, std::uint64_t log_time_ns, std::string_view data) {
  if (channel_id >= sequence_.size()) throw std::invalid_argument("McapWriter: no channel " + std::to_string(channel_id));
  std::string content;
  content.reserve(22 + data.size());
  put(content, channel_id);
  put(content, sequence_[channel_id]++);
  put(content, log_time_ns);
  put(content, log_time_ns);
  content.append(data);
  record(kMessage, content);
}

void McapWriter::finish() {
  std::string data_end;
  put(data_end, std::uint32_t{0});  // no CRC of the data section
  record(kDataEnd, data_end);
  std::string footer;
  put(footer, std::uint64_t{0});  // no summary section
  put(footer, std::uint64_t{0});  // no summary offsets
  put(footer, std::uint32_t{0});  // no summary CRC
  record(kFooter, footer);
  out_.write(kMagic, sizeof kMagic);
  finished_ = true;
}

}  // namespace voroswarm::report
