#pragma once
// DDS Security for the runtime (Cyclone's authentication, access-control and crypto plugins): a
// swarm keystore in the layout ROS 2's SROS2 uses, and the files one participant needs from it.
// One certificate authority signs every identity and the governance and permission documents;
// each drone may publish only its own beacon, set-point and pose and read only its own input, the
// world the reverse; discovery, liveliness and data are encrypted and signed.
#include <filesystem>
#include <string>

namespace voroswarm::net {

/// What one participant presents: its identity and the documents that say what it may do.
struct SecurityFiles {
  std::filesystem::path identity_ca, certificate, private_key;         ///< PEM
  std::filesystem::path permissions_ca, governance, permissions;       ///< PEM, signed S/MIME (.p7s)

  /// The files of `enclave` ("uav3", "world") in the keystore: keystore/enclaves/voroswarm/<enclave>/.
  /// Throws std::runtime_error naming the first file missing.
  static SecurityFiles of(const std::filesystem::path& keystore, const std::string& enclave);
  /// The <Security> element of Cyclone's configuration.
  std::string cyclone_xml() const;
};

/// The enclave name of drone `id` ("uav3") and of the world ("world").
std::string drone_enclave(int id);
inline constexpr const char* kWorldEnclave = "world";

/// Creates the keystore in `dir` (which must not exist or be empty) for drones 0 … drones − 1
/// and the world: public/ca.cert.pem, private/ca.key.pem, enclaves/governance.{xml,p7s}, and per
/// enclave under enclaves/voroswarm/<name>/ cert.pem, key.pem, identity_ca.cert.pem,
/// permissions_ca.cert.pem, governance.p7s, permissions.{xml,p7s}. Uses the openssl command;
/// certificates are valid for `days`. Throws std::runtime_error naming what failed.
void create_keystore(const std::filesystem::path& dir, int drones, int days = 3650);

}  // namespace voroswarm::net
