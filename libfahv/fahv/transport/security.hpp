#pragma once
// DDS-Security for a participant (Fast DDS 2.9's builtin plugins: PKI-DH
// authentication, Access-Permissions access control, AES-GCM-GMAC crypto),
// from the folder scripts/make_security.sh makes:
//   DIR/identity_ca.cert.pem, DIR/permissions_ca.cert.pem, DIR/governance.p7s
//   DIR/<participant name>/cert.pem, key.pem, permissions.p7s
// Before a secure participant is created every file is checked (it exists, is
// readable, parses, the certificate is this participant's and issued by the
// identity CA, the key is the certificate's, governance and permissions are
// signed by the permissions CA and the permissions grant this certificate's
// subject), so a node refuses to start naming the file instead of leaving
// Fast DDS to fail without saying which.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace fahv::transport {

struct SecurityFiles {
  std::filesystem::path dir;             // absolute
  std::filesystem::path identity_ca;     // DIR/identity_ca.cert.pem
  std::filesystem::path permissions_ca;  // DIR/permissions_ca.cert.pem
  std::filesystem::path governance;      // DIR/governance.p7s
  std::filesystem::path certificate;     // DIR/<name>/cert.pem
  std::filesystem::path private_key;     // DIR/<name>/key.pem
  std::filesystem::path permissions;     // DIR/<name>/permissions.p7s
};

// A missing, unreadable or invalid security file (a usage error: exit code 2).
class SecurityError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The files of participant `name` in `dir` (not checked).
SecurityFiles security_files(const std::filesystem::path& dir, std::string_view name);

// Checks every file for participant `name`; throws SecurityError naming the
// file, what is wrong with it and what was expected.
void check_security_files(const SecurityFiles& files, std::string_view name);

// Turns the builtin security plugins on with these files (participant properties).
void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& files);

}  // namespace fahv::transport
