// SHA-256 against the FIPS 180-4 test vectors, including a message over one block.
#include <catch2/catch.hpp>

#include <siglab/plugin/sha256.hpp>
#include "process.hpp"

TEST_CASE("sha256 of the standard test vectors", "[sha256]") {
  siglab::test::TempDir dir("sha");
  siglab::test::write_file(dir.file("abc"), "abc");
  CHECK(siglab::plugin::sha256_file(dir.file("abc")) ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  siglab::test::write_file(dir.file("empty"), "");
  CHECK(siglab::plugin::sha256_file(dir.file("empty")) ==
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  siglab::test::write_file(dir.file("two"), "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq");
  CHECK(siglab::plugin::sha256_file(dir.file("two")) ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  siglab::test::write_file(dir.file("million"), std::string(1000000, 'a'));
  CHECK(siglab::plugin::sha256_file(dir.file("million")) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  CHECK_THROWS(siglab::plugin::sha256_file(dir.file("missing")));
  // In memory, the same digests (one block, two blocks, a million bytes fed as one span).
  const std::string two = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  CHECK(siglab::plugin::sha256_bytes({reinterpret_cast<const uint8_t*>(two.data()), two.size()}) ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  const std::vector<uint8_t> million(1000000, uint8_t('a'));
  CHECK(siglab::plugin::sha256_bytes(million) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}
