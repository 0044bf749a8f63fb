#include "voroswarm/net/security.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <ctime>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "voroswarm/net/internal/xml_text.hpp"

namespace voroswarm::net {
namespace {

namespace fs = std::filesystem;

// Runs openssl with the arguments, its output to a log beside the keystore; throws with the log.
void openssl(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv = {const_cast<char*>("openssl")};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("keys: cannot start openssl");
  if (pid == 0) {
    if (FILE* f = std::fopen(log.c_str(), "w")) dup2(fileno(f), 1), dup2(fileno(f), 2);
    execvp("openssl", argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  std::ifstream in(log);
  const std::string why((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  throw std::runtime_error("keys: openssl " + args.front() + " failed" +
                           (WIFEXITED(status) && WEXITSTATUS(status) == 127 ? " (is the openssl command installed?)" : ": " + why));
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out.flush()) throw std::runtime_error("keys: cannot write " + path.string());
}

std::string utc(std::time_t t) {
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", std::gmtime(&t));
  return text;
}

constexpr const char* kDomains = "<domains><id_range><min>0</min><max>230</max></id_range></domains>";

// Authenticated participants only, every topic read- and write-controlled, all of it encrypted.
std::string governance() {
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      )") + kDomains + R"(
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string topics(const std::vector<std::string>& names) {
  std::string out = "<topics>";
  for (const std::string& n : names) out += "<topic>" + n + "</topic>";
  return out + "</topics>";
}

// What the enclave may publish and read, nothing else.
std::string permissions(const std::string& enclave, const std::vector<std::string>& publish, const std::vector<std::string>& subscribe, int days) {
  const std::time_t now = std::time(nullptr);
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")") + enclave + R"(">
      <subject_name>CN=)" + enclave + R"(</subject_name>
      <validity><not_before>)" + utc(now - 86400) + "</not_before><not_after>" + utc(now + 86400L * days) + R"(</not_after></validity>
      <allow_rule>
        )" + kDomains + R"(
        <publish>)" + topics(publish) + R"(</publish>
        <subscribe>)" + topics(subscribe) + R"(</subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

}  // namespace

std::string drone_enclave(int id) { return "uav" + std::to_string(id); }

SecurityFiles SecurityFiles::of(const fs::path& keystore, const std::string& enclave) {
  const fs::path d = keystore / "enclaves" / "voroswarm" / enclave;
  SecurityFiles f{d / "identity_ca.cert.pem", d / "cert.pem", d / "key.pem", d / "permissions_ca.cert.pem", d / "governance.p7s", d / "permissions.p7s"};
  for (const fs::path* p : {&f.identity_ca, &f.certificate, &f.private_key, &f.permissions_ca, &f.governance, &f.permissions})
    if (!fs::is_regular_file(*p))
      throw std::runtime_error(p->string() + ": missing (a keystore made by `voroswarm keys create` for enclave " + enclave + "?)");
  return f;
}

std::string SecurityFiles::cyclone_xml() const {
  auto file = [](const fs::path& p) { return internal::xml_escaped("file:" + fs::absolute(p).string()); };
  const std::string plugins = VOROSWARM_DDS_SECURITY_DIR;
  return "<Security><Authentication><Library path=\"" + plugins + "/libdds_security_auth.so\" initFunction=\"init_authentication\" "
         "finalizeFunction=\"finalize_authentication\"/><IdentityCA>" + file(identity_ca) + "</IdentityCA><IdentityCertificate>" +
         file(certificate) + "</IdentityCertificate><PrivateKey>" + file(private_key) + "</PrivateKey></Authentication>"
         "<AccessControl><Library path=\"" + plugins + "/libdds_security_ac.so\" initFunction=\"init_access_control\" "
         "finalizeFunction=\"finalize_access_control\"/><PermissionsCA>" + file(permissions_ca) + "</PermissionsCA><Governance>" +
         file(governance) + "</Governance><Permissions>" + file(permissions) + "</Permissions></AccessControl>"
         "<Cryptographic><Library path=\"" + plugins + "/libdds_security_crypto.so\" initFunction=\"init_crypto\" "
         "finalizeFunction=\"finalize_crypto\"/></Cryptographic></Security>";
}

void create_keystore(const fs::path& dir, int drones, int days) {
  if (drones < 1) throw std::runtime_error("keys: expected at least one drone, got " + std::to_string(drones));
  if (fs::exists(dir) && !fs::is_empty(dir)) throw std::runtime_error(dir.string() + ": exists and is not empty");
  const fs::path pub = dir / "public", priv = dir / "private", enclaves = dir / "enclaves";
  for (const fs::path& d : {pub, priv, enclaves / "voroswarm"}) fs::create_directories(d);
  fs::permissions(priv, fs::perms::owner_all, fs::perm_options::replace);
  const fs::path log = dir / "openssl.log";
  const fs::path ca_cert = pub / "ca.cert.pem", ca_key = priv / "ca.key.pem";
  const std::vector<std::string> ec = {"-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"};
  std::vector<std::string> ca = {"req", "-x509"};
  ca.insert(ca.end(), ec.begin(), ec.end());
  ca.insert(ca.end(), {"-keyout", ca_key.string(), "-out", ca_cert.string(), "-days", std::to_string(days), "-subj", "/CN=voroswarm swarm CA"});
  openssl(ca, log);
  auto sign = [&](const fs::path& in, const fs::path& out) {
    openssl({"smime", "-sign", "-text", "-in", in.string(), "-out", out.string(), "-signer", ca_cert.string(), "-inkey", ca_key.string()}, log);
  };
  write(enclaves / "governance.xml", governance());
  sign(enclaves / "governance.xml", enclaves / "governance.p7s");

  auto enclave = [&](const std::string& name, const std::vector<std::string>& publish, const std::vector<std::string>& subscribe) {
    const fs::path d = enclaves / "voroswarm" / name;
    fs::create_directories(d);
    std::vector<std::string> req = {"req"};
    req.insert(req.end(), ec.begin(), ec.end());
    req.insert(req.end(), {"-keyout", (d / "key.pem").string(), "-out", (d / "req.pem").string(), "-subj", "/CN=" + name});
    openssl(req, log);
    openssl({"x509", "-req", "-in", (d / "req.pem").string(), "-CA", ca_cert.string(), "-CAkey", ca_key.string(), "-set_serial",
             std::to_string(1000 + static_cast<long>(std::hash<std::string>{}(name) % 1000000)), "-out", (d / "cert.pem").string(), "-days",
             std::to_string(days)},
            log);
    fs::remove(d / "req.pem");
    for (const char* copy : {"identity_ca.cert.pem", "permissions_ca.cert.pem"}) fs::copy_file(ca_cert, d / copy);
    fs::copy_file(enclaves / "governance.p7s", d / "governance.p7s");
    write(d / "permissions.xml", permissions(name, publish, subscribe, days));
    sign(d / "permissions.xml", d / "permissions.p7s");
  };
  std::vector<std::string> inputs, answers;
  for (int id = 0; id < drones; ++id) {
    const std::string t = "rt/uav" + std::to_string(id) + "/";
    enclave(drone_enclave(id), {t + "beacon", t + "set_point", t + "pose"}, {t + "input"});
    inputs.push_back(t + "input");
    answers.insert(answers.end(), {t + "beacon", t + "set_point"});
  }
  enclave(kWorldEnclave, inputs, answers);
  fs::remove(log);
}

}  // namespace voroswarm::net
