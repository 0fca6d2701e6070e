#include "common/dds/SecurityFiles.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include <openssl/bio.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include "common/dds/DdsError.hpp"

namespace railcosim::dds {
namespace {

namespace fs = std::filesystem;

struct BioFree {
  void operator()(BIO* b) const { BIO_free(b); }
};
struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
struct KeyFree {
  void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
struct Pkcs7Free {
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
struct StoreFree {
  void operator()(X509_STORE* s) const { X509_STORE_free(s); }
};
using Bio = std::unique_ptr<BIO, BioFree>;

/// Opens a security file for reading, or throws naming it.
Bio openFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw DdsError("security file '" + path + "' is missing" +
                   (errno == ENOENT ? std::string() : std::string(": ") + std::strerror(errno)));
  }
  if (!S_ISREG(st.st_mode)) throw DdsError("security file '" + path + "' is not a regular file");
  if (st.st_size > 1 << 20) throw DdsError("security file '" + path + "' is larger than 1 MiB");
  FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    throw DdsError("security file '" + path + "' is unreadable: " + std::strerror(errno));
  }
  Bio bio(BIO_new_fp(f, BIO_CLOSE));
  if (!bio) {
    std::fclose(f);
    throw DdsError("security file '" + path + "' cannot be read");
  }
  return bio;
}

std::unique_ptr<X509, X509Free> readCertificate(const std::string& path) {
  auto bio = openFile(path);
  std::unique_ptr<X509, X509Free> x(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!x) throw DdsError("security file '" + path + "' is not a PEM certificate");
  return x;
}

std::string asText(const ASN1_TIME* t) {
  Bio mem(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(mem.get(), t);
  char* data = nullptr;
  const long n = BIO_get_mem_data(mem.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

void checkDates(X509* x, const std::string& path) {
  if (X509_cmp_current_time(X509_get0_notAfter(x)) <= 0) {
    throw DdsError("security file '" + path + "' expired on " + asText(X509_get0_notAfter(x)));
  }
  if (X509_cmp_current_time(X509_get0_notBefore(x)) >= 0) {
    throw DdsError("security file '" + path + "' is not valid before " +
                   asText(X509_get0_notBefore(x)));
  }
}

/// A signed S/MIME document (governance, permissions) must verify against the CA.
void checkSigned(const std::string& path, X509* ca, const std::string& caPath) {
  auto bio = openFile(path);
  BIO* content = nullptr;
  std::unique_ptr<PKCS7, Pkcs7Free> p7(SMIME_read_PKCS7(bio.get(), &content));
  Bio contentOwner(content);
  if (!p7) throw DdsError("security file '" + path + "' is not a signed S/MIME document");
  std::unique_ptr<X509_STORE, StoreFree> store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    throw DdsError("security file '" + path + "' is not signed by the CA of '" + caPath +
                   "' (signed by another CA, or altered)");
  }
}

}  // namespace

SecurityFiles::SecurityFiles(const std::string& dir, const std::string& identity)
    : dir_(fs::absolute(dir).lexically_normal().string()), identity_(identity) {
  ca_ = (fs::path(dir_) / "ca.pem").string();
  governance_ = (fs::path(dir_) / "governance.smime").string();
  const fs::path id = fs::path(dir_) / identity_;
  cert_ = (id / "cert.pem").string();
  key_ = (id / "key.pem").string();
  permissions_ = (id / "permissions.smime").string();
}

void SecurityFiles::check() const {
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) {
    throw DdsError("--security '" + dir_ +
                   "' is not a folder (make one with launch_scripts/make_security.sh)");
  }
  if (!fs::is_directory(fs::path(dir_) / identity_, ec)) {
    throw DdsError("--security '" + dir_ + "' has no identity '" + identity_ +
                   "' (folder missing; choose one with --identity)");
  }
  const auto ca = readCertificate(ca_);
  checkDates(ca.get(), ca_);
  const auto cert = readCertificate(cert_);
  checkDates(cert.get(), cert_);
  if (X509_verify(cert.get(), X509_get0_pubkey(ca.get())) != 1) {
    throw DdsError("security file '" + cert_ + "' is not signed by the CA of '" + ca_ +
                   "' (signed by another CA)");
  }
  {
    struct stat st {};
    if (::stat(key_.c_str(), &st) == 0 && (st.st_mode & 0077) != 0) {
      char mode[8];
      std::snprintf(mode, sizeof(mode), "%04o", static_cast<unsigned>(st.st_mode & 07777));
      throw DdsError("security file '" + key_ + "' may be read by others (mode " + mode +
                     "): chmod 600 it");
    }
    auto bio = openFile(key_);
    std::unique_ptr<EVP_PKEY, KeyFree> key(
        PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
    if (!key) throw DdsError("security file '" + key_ + "' is not a PEM private key");
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      throw DdsError("security file '" + key_ + "' does not belong to '" + cert_ + "'");
    }
  }
  checkSigned(governance_, ca.get(), ca_);
  checkSigned(permissions_, ca.get(), ca_);
}

std::vector<std::pair<std::string, std::string>> SecurityFiles::properties() const {
  const auto uri = [](const std::string& p) { return "file://" + p; };
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri(ca_)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(cert_)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri(key_)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(ca_)},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri(governance_)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri(permissions_)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

}  // namespace railcosim::dds
