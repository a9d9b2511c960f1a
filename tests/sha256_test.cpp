// The one streaming SHA-256 (verification/documents/sha256.hpp) against FIPS 180-2's test vectors,
// whole and streamed in pieces and from a stream longer than its 64 kB block.
#include "verification/documents/sha256.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "verification/documents/provenance.hpp"

namespace rocksph {
namespace {

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  Sha256 pieces;
  pieces.update("a");
  pieces.update("bc");
  EXPECT_EQ(pieces.hex(), sha256_hex("abc"));
}

TEST(Sha256, AStreamOfManyBlocksIsTheWholeOfIt) {
  // One million 'a': FIPS 180-2's third vector, 15 blocks and a part of the stream's 64 kB.
  std::istringstream in(std::string(1000000, 'a'));
  Sha256 h;
  bool ok = false;
  EXPECT_EQ(h.update(in, ok), 1000000u);
  EXPECT_TRUE(ok);
  EXPECT_EQ(h.hex(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

}  // namespace
}  // namespace rocksph
