#include "voroswarm/net/dds.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "voroswarm/net/internal/xml_text.hpp"
#include "voroswarm/net/type_hash.hpp"

namespace voroswarm::net {
namespace {

dds_entity_t checked(dds_entity_t e, const std::string& what) {
  if (e < 0) throw DdsError(what, e);
  return e;
}

// Reliable, keep last 10 and transient local (rclcpp's default but for the durability), or the
// sensor-data profile (best effort, keep last 5, volatile). Transient local because discovery is
// not symmetric: a writer may know a reader, and write, before that reader knows the writer; a
// volatile reader then starts at the writer's next sample and the first ones (a drone's first
// measurement and request) are lost, while a transient-local one fetches what the writer kept.
// Volatile ROS 2 subscribers still match these writers.
dds_qos_t* endpoint_qos(Reliability reliability) {
  dds_qos_t* qos = dds_create_qos();
  if (reliability == Reliability::reliable) {
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    // How many a writer keeps for late readers (Cyclone's default: 1).
    dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, 10, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 5);
    dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  }
  return qos;
}

}  // namespace

DdsError::DdsError(const std::string& what, dds_return_t code) : std::runtime_error(what + ": " + dds_strretcode(code)) {}

void NetworkConfig::validate() const {
  if (domain_id > 230) throw std::invalid_argument("domain: expected 0 to 230, got " + std::to_string(domain_id));
  if (max_participants < 1 || max_participants > 120)
    throw std::invalid_argument("max_participants: expected 1 to 120, got " + std::to_string(max_participants));
  for (const char c : tag)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      throw std::invalid_argument("tag: expected letters, digits, '-', '_' or '.', got '" + tag + "'");
}

std::string NetworkConfig::cyclone_xml() const {
  std::string xml = "<CycloneDDS><Domain Id=\"any\">";
  if (loopback)
    xml += "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces><AllowMulticast>false</AllowMulticast></General>";
  xml += "<Discovery>";
  if (loopback)
    // A process that starts after another hears of it at the next announcement: every second
    // rather than Cyclone's 30 s, so that start order never costs a run its first half minute.
    xml += "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>" + std::to_string(max_participants) +
           "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers><SPDPInterval>1s</SPDPInterval>";
  if (!tag.empty()) xml += "<Tag>" + internal::xml_escaped(tag) + "</Tag>";
  xml += "</Discovery>";
  if (security) xml += security->cyclone_xml();
  xml += "</Domain></CycloneDDS>";
  return xml;
}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = other.handle_;
    other.handle_ = 0;
  }
  return *this;
}

Entity::~Entity() {
  if (handle_ > 0) dds_delete(handle_);
}

Participant::Participant(const NetworkConfig& config) {
  config.validate();
  const std::string xml = config.cyclone_xml();
  // A second participant of this process in the same domain shares the domain made first.
  const dds_entity_t domain = dds_create_domain(config.domain_id, xml.c_str());
  if (domain < 0 && domain != DDS_RETCODE_PRECONDITION_NOT_MET) throw DdsError("creating DDS domain " + std::to_string(config.domain_id), domain);
  if (domain > 0) domain_ = Entity(domain);
  dds_qos_t* qos = dds_create_qos();
  const std::string enclave = "enclave=/" + (config.security ? "voroswarm/" + config.enclave : std::string()) + ";";  // as ROS 2's
  dds_qset_userdata(qos, enclave.data(), enclave.size());
  const dds_entity_t p = dds_create_participant(config.domain_id, qos, nullptr);
  dds_delete_qos(qos);
  participant_ = Entity(checked(p, "creating the DDS participant"));
}

namespace {

// The topic, and on it the endpoint `create` makes (dds_create_writer or dds_create_reader), with
// the type hash in its USER_DATA as ROS 2 endpoints carry it.
template <class Create>
std::pair<Entity, Entity> endpoint(const Participant& participant, const dds_topic_descriptor_t& type, const std::string& topic,
                                   Reliability reliability, Create create, const char* what) {
  Entity t(checked(dds_create_topic(participant.handle(), &type, topic.c_str(), nullptr, nullptr), "creating topic " + topic));
  dds_qos_t* qos = endpoint_qos(reliability);
  const std::string user_data = endpoint_user_data(type.m_typename);
  dds_qset_userdata(qos, user_data.data(), user_data.size());
  const dds_entity_t e = create(participant.handle(), t.handle(), qos, nullptr);
  dds_delete_qos(qos);
  return {std::move(t), Entity(checked(e, std::string("creating ") + what + " on " + topic))};
}

}  // namespace

Writer::Writer(const Participant& participant, const dds_topic_descriptor_t& type, const std::string& topic, Reliability reliability) {
  std::tie(topic_, writer_) = endpoint(participant, type, topic, reliability, dds_create_writer, "a writer");
}

void Writer::write(const void* sample) const {
  const dds_return_t rc = dds_write(writer_.handle(), sample);
  if (rc < 0) throw DdsError("writing", rc);
}

std::uint32_t Writer::matched() const {
  dds_publication_matched_status_t status;
  return dds_get_publication_matched_status(writer_.handle(), &status) < 0 ? 0 : status.current_count;
}

Reader::Reader(const Participant& participant, const dds_topic_descriptor_t& type, const std::string& topic, Reliability reliability) {
  std::tie(topic_, reader_) = endpoint(participant, type, topic, reliability, dds_create_reader, "a reader");
  condition_ = Entity(checked(dds_create_readcondition(reader_.handle(), DDS_ANY_STATE), "creating a read condition on " + topic));
}

std::int64_t wall_clock_ns() { return dds_time(); }

std::size_t Reader::take(const std::function<void(const void*, std::int64_t)>& sample) const {
  constexpr std::size_t kBatch = 16;
  std::size_t taken = 0;
  while (true) {
    void* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(reader_.handle(), samples, infos, kBatch, kBatch);
    if (n < 0) throw DdsError("taking samples", n);
    for (dds_return_t k = 0; k < n; ++k)
      if (infos[k].valid_data) sample(samples[k], infos[k].source_timestamp), ++taken;
    if (n > 0) dds_return_loan(reader_.handle(), samples, n);
    if (n < static_cast<dds_return_t>(kBatch)) return taken;
  }
}

std::uint32_t Reader::matched() const {
  dds_subscription_matched_status_t status;
  return dds_get_subscription_matched_status(reader_.handle(), &status) < 0 ? 0 : status.current_count;
}

WaitSet::WaitSet(const Participant& participant)
    : waitset_(checked(dds_create_waitset(participant.handle()), "creating a wait set")) {}

void WaitSet::attach(const Reader& reader) {
  const dds_return_t rc = dds_waitset_attach(waitset_.handle(), reader.data_available(), reader.handle());
  if (rc < 0) throw DdsError("attaching a reader to a wait set", rc);
}

bool WaitSet::wait(double timeout_s) const {
  const auto ns = static_cast<dds_duration_t>(std::llround(std::max(0.0, timeout_s) * 1e9));
  const dds_return_t n = dds_waitset_wait(waitset_.handle(), nullptr, 0, ns);
  if (n < 0) throw DdsError("waiting for data", n);
  return n > 0;
}

}  // namespace voroswarm::net
