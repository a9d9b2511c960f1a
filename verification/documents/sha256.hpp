#pragma once
// SHA-256 (OpenSSL EVP) as one streaming digest: every hash rocksph records (a file's, the reference
// folder's, a document's bytes) is made by this one class, so a change to how digests are made is
// made once.
#include <cstdint>
#include <istream>
#include <memory>
#include <string>
#include <string_view>

struct evp_md_ctx_st;

namespace rocksph {

class Sha256 {
 public:
  Sha256();  // std::runtime_error when OpenSSL cannot start a digest
  void update(std::string_view bytes);
  // Everything `in` holds, in 64 kB blocks (a file of any size); the bytes read. false in `ok` when
  // the stream failed other than at its end.
  std::uintmax_t update(std::istream& in, bool& ok);
  // 64 lowercase hex digits; the digest is finished (no update after it).
  std::string hex();

 private:
  std::unique_ptr<evp_md_ctx_st, void (*)(evp_md_ctx_st*)> ctx_;
};

}  // namespace rocksph
