// model.pt's seal (src/io/model_seal.cc): every single-bit change anywhere in a sealed file is
// refused, a file without a seal is told apart from a damaged one, and only a zip archive can be
// sealed.
#include "sinav/io/model_seal.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace sinav {
namespace {

// A zip archive's smallest shape: some entry bytes, then an end record without a comment.
std::string tiny_zip() {
  std::string z = "PK\x03\x04 entries, code and tensors stand here";
  const unsigned char end[22] = {0x50, 0x4b, 0x05, 0x06, 0, 0, 0, 0, 1, 0, 1, 0,
                                 0x2e, 0, 0, 0, 0x10, 0, 0, 0, 0, 0};
  z.append(reinterpret_cast<const char*>(end), sizeof end);
  return z;
}

TEST(ModelSeal, EveryFlippedBitIsRefused) {
  const std::string sealed = seal_model_file(tiny_zip());
  ASSERT_EQ(check_model_seal(sealed, "m.pt"), ModelSeal::kSealed);
  for (size_t byte = 0; byte < sealed.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string damaged = sealed;
      damaged[byte] = static_cast<char>(damaged[byte] ^ (1 << bit));
      EXPECT_THROW(check_model_seal(damaged, "m.pt"), std::runtime_error)
          << "byte " << byte << " bit " << bit;
    }
  }
}

TEST(ModelSeal, UnsealedTruncatedAndForeignFiles) {
  EXPECT_EQ(check_model_seal(tiny_zip(), "old.pt"), ModelSeal::kUnsealed);
  const std::string sealed = seal_model_file(tiny_zip());
  try {
    check_model_seal(sealed.substr(0, sealed.size() - 3), "cut.pt");
    FAIL() << "a truncated file passed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.pt"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_model_seal("", "empty.pt"), std::runtime_error);
  EXPECT_THROW(check_model_seal("just some text\n", "t.pt"), std::runtime_error);
  EXPECT_THROW(seal_model_file("not a zip"), std::invalid_argument);
  EXPECT_THROW(seal_model_file(sealed), std::invalid_argument);  // sealed once only
}

}  // namespace
}  // namespace sinav
