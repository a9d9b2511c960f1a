#include "verification/documents/sha256.hpp"

#include <openssl/evp.h>

#include <array>
#include <stdexcept>

namespace rocksph {

Sha256::Sha256() : ctx_(EVP_MD_CTX_new(), &EVP_MD_CTX_free) {
  if (!ctx_ || EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("sha256: OpenSSL EVP_DigestInit_ex failed");
}

void Sha256::update(std::string_view bytes) {
  if (EVP_DigestUpdate(ctx_.get(), bytes.data(), bytes.size()) != 1) throw std::runtime_error("sha256: EVP_DigestUpdate failed");
}

std::uintmax_t Sha256::update(std::istream& in, bool& ok) {
  std::array<char, 1 << 16> buf;
  std::uintmax_t read = 0;
  while (in) {
    in.read(buf.data(), buf.size());
    const auto n = static_cast<std::size_t>(in.gcount());
    if (n > 0) update(std::string_view(buf.data(), n));
    read += n;
  }
  ok = !in.bad();
  return read;
}

std::string Sha256::hex() {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_DigestFinal_ex(ctx_.get(), md, &len) != 1) throw std::runtime_error("sha256: EVP_DigestFinal_ex failed");
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < len; ++i) {
    out += digits[md[i] >> 4];
    out += digits[md[i] & 15];
  }
  return out;
}

}  // namespace rocksph
