#include "fahv/transport/security.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <unistd.h>

#include <algorithm>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <memory>
#include <string>

namespace fahv::transport {
namespace {

namespace fs = std::filesystem;

template <auto Free>
struct Deleter {
  template <class T>
  void operator()(T* p) const {
    Free(p);
  }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO_free_all>>;
using X509Ptr = std::unique_ptr<X509, Deleter<X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY_free>>;
using StorePtr = std::unique_ptr<X509_STORE, Deleter<X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX_free>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7_free>>;

// "DIR/plant_node/cert.pem (the identity certificate of plant_node): WHAT"
[[noreturn]] void fail(const fs::path& file, const std::string& role, const std::string& what) {
  throw SecurityError("security file " + file.string() + " (" + role + "): " + what);
}

std::string openssl_error() {
  const unsigned long e = ERR_get_error();
  ERR_clear_error();
  if (e == 0) return "no detail";
  char buf[256];
  ERR_error_string_n(e, buf, sizeof buf);
  return buf;
}

Bio open_readable(const fs::path& file, const std::string& role) {
  std::error_code ec;
  const auto st = fs::status(file, ec);
  if (!fs::exists(st))
    fail(file, role, "missing (make the files with scripts/make_security.sh DIR)");
  if (!fs::is_regular_file(st)) fail(file, role, "not a regular file");
  if (::access(file.c_str(), R_OK) != 0) fail(file, role, "not readable by this user");
  Bio bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) fail(file, role, "cannot be opened (" + openssl_error() + ")");
  return bio;
}

X509Ptr read_certificate(const fs::path& file, const std::string& role) {
  Bio bio = open_readable(file, role);
  X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) fail(file, role, "not a PEM certificate (" + openssl_error() + ")");
  return cert;
}

X509Ptr read_ca(const fs::path& file, const std::string& role) {
  X509Ptr ca = read_certificate(file, role);
  if (X509_check_ca(ca.get()) == 0)
    fail(file, role, "not a CA certificate (basicConstraints CA:TRUE)");
  return ca;
}

StorePtr store_of(X509* ca) {
  StorePtr store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca) != 1)
    throw std::runtime_error("OpenSSL: cannot make a certificate store (" + openssl_error() + ")");
  return store;
}

std::string subject_rfc2253(X509* cert) {
  Bio mem(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(mem.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long n = BIO_get_mem_data(mem.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string common_name(X509* cert) {
  X509_NAME* name = X509_get_subject_name(cert);
  const int i = X509_NAME_get_index_by_NID(name, NID_commonName, -1);
  if (i < 0) return {};
  const ASN1_STRING* s = X509_NAME_ENTRY_get_data(X509_NAME_get_entry(name, i));
  return std::string(reinterpret_cast<const char*>(ASN1_STRING_get0_data(s)),
                     static_cast<std::size_t>(ASN1_STRING_length(s)));
}

// The text of an S/MIME document signed by the CA in `store` (openssl smime
// -sign -text), as Fast DDS's Access-Permissions plugin verifies it.
std::string read_signed(const fs::path& file, const std::string& role, X509_STORE* store,
                        const fs::path& ca_file) {
  Bio bio = open_readable(file, role);
  BIO* content = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(bio.get(), &content));
  Bio content_owner(content);
  if (!p7) fail(file, role, "not an S/MIME signed document (" + openssl_error() + ")");
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store, content, out.get(), PKCS7_TEXT) != 1) {
    fail(file, role,
         "its signature does not verify against " + ca_file.string() + " (" + openssl_error() +
             "): signed by another CA, or changed after signing");
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

// "CN=a, O=b" -> "CN=a,O=b": RFC 2253 names compared without the optional spaces.
std::string squeeze(std::string s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == ' ' && (out.empty() || out.back() == ',' || out.back() == '=' ||
                     (i + 1 < s.size() && (s[i + 1] == ',' || s[i + 1] == '='))))
      continue;
    out += c;
  }
  return out;
}

std::string file_uri(const fs::path& p) {
  return "file://" + p.string();
}

}  // namespace

SecurityFiles security_files(const fs::path& dir, std::string_view name) {
  SecurityFiles f;
  std::error_code ec;
  f.dir = fs::absolute(dir, ec).lexically_normal();
  if (ec) f.dir = dir;
  f.identity_ca = f.dir / "identity_ca.cert.pem";
  f.permissions_ca = f.dir / "permissions_ca.cert.pem";
  f.governance = f.dir / "governance.p7s";
  const fs::path own = f.dir / std::string(name);
  f.certificate = own / "cert.pem";
  f.private_key = own / "key.pem";
  f.permissions = own / "permissions.p7s";
  return f;
}

void check_security_files(const SecurityFiles& f, std::string_view name_view) {
  const std::string name(name_view);
  std::error_code ec;
  if (!fs::is_directory(f.dir, ec)) {
    throw SecurityError("security folder " + f.dir.string() +
                        ": missing or not a folder (make it with scripts/make_security.sh " +
                        f.dir.string() + ")");
  }
  ERR_clear_error();
  // Identity: the certificate names this participant and comes from the identity CA.
  const std::string cert_role = "the identity certificate of " + name;
  const X509Ptr identity_ca = read_ca(f.identity_ca, "the identity CA");
  const X509Ptr cert = read_certificate(f.certificate, cert_role);
  const std::string cn = common_name(cert.get());
  if (cn != name) {
    fail(f.certificate, cert_role,
         "it is the certificate of '" + cn + "' (subject " + subject_rfc2253(cert.get()) +
             "), not of " + name);
  }
  {
    const StorePtr store = store_of(identity_ca.get());
    StoreCtxPtr ctx(X509_STORE_CTX_new());
    if (!ctx || X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr) != 1)
      throw std::runtime_error("OpenSSL: cannot verify a certificate (" + openssl_error() + ")");
    if (X509_verify_cert(ctx.get()) != 1) {
      fail(f.certificate, cert_role,
           std::string("it does not verify against ") + f.identity_ca.string() + " (" +
               X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())) + ")");
    }
  }
  {
    const std::string role = "the private key of " + name;
    Bio bio = open_readable(f.private_key, role);
    // No passphrase prompt: the nodes need an unencrypted key.
    KeyPtr key(PEM_read_bio_PrivateKey(
        bio.get(), nullptr, [](char*, int, int, void*) { return 0; }, nullptr));
    if (!key)
      fail(f.private_key, role, "not an unencrypted PEM private key (" + openssl_error() + ")");
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      fail(f.private_key, role, "it is not the key of " + f.certificate.string());
    }
  }
  // Access control: governance and permissions signed by the permissions CA,
  // the permissions granted to this certificate's subject.
  const X509Ptr permissions_ca = read_ca(f.permissions_ca, "the permissions CA");
  const StorePtr store = store_of(permissions_ca.get());
  const std::string governance =
      read_signed(f.governance, "the governance", store.get(), f.permissions_ca);
  if (governance.find("<domain_access_rules>") == std::string::npos)
    fail(f.governance, "the governance", "signed, but it has no <domain_access_rules>");
  const std::string perm_role = "the permissions of " + name;
  const std::string permissions =
      read_signed(f.permissions, perm_role, store.get(), f.permissions_ca);
  const std::string open = "<subject_name>", close = "</subject_name>";
  const std::string subject = subject_rfc2253(cert.get());
  bool granted = false;
  std::string seen;
  for (std::size_t pos = permissions.find(open); pos != std::string::npos;
       pos = permissions.find(open, pos + 1)) {
    const std::size_t start = pos + open.size();
    const std::size_t end = permissions.find(close, start);
    if (end == std::string::npos) break;
    const std::string s = permissions.substr(start, end - start);
    seen += (seen.empty() ? "" : "; ") + s;
    granted = granted || squeeze(s) == squeeze(subject);
  }
  if (!granted) {
    fail(f.permissions, perm_role,
         "it grants " + (seen.empty() ? std::string("no subject") : "'" + seen + "'") +
             ", not the subject of " + f.certificate.string() + " ('" + subject + "')");
  }
}

void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& f) {
  auto& p = qos.properties().properties();
  auto set = [&](const std::string& key, const std::string& value) { p.emplace_back(key, value); };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", file_uri(f.identity_ca));
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", file_uri(f.certificate));
  set("dds.sec.auth.builtin.PKI-DH.private_key", file_uri(f.private_key));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", file_uri(f.permissions_ca));
  set("dds.sec.access.builtin.Access-Permissions.governance", file_uri(f.governance));
  set("dds.sec.access.builtin.Access-Permissions.permissions", file_uri(f.permissions));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace fahv::transport
