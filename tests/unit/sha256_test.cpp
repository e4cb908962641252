// Unit tests of the SHA-256 digest: the FIPS 180-4 example vectors (one block, the empty message, two blocks, a
// million bytes) and files hashed the same as by Debian's sha256sum, run as a separate process.
#include "output/sha256.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "support/process.hpp"
#include "support/scratch_directory_test.hpp"

namespace {

using swesph::sha256_file_hex;
using swesph::sha256_hex;

// The FIPS 180-4 example messages (NIST's "SHA256.pdf" and "SHA2_Additional.pdf" worked examples).
TEST(Sha256, MatchesTheFipsVectorForAbc) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, MatchesTheFipsVectorForTheEmptyMessage) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

// 56 bytes: the length no longer fits in the first block, so padding spills into a second one.
TEST(Sha256, MatchesTheFipsVectorForThe448BitTwoBlockMessage) {
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, MatchesTheFipsVectorForAMillionLetterAs) {
  EXPECT_EQ(sha256_hex(std::string(1'000'000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

class Sha256File : public swesph::testing::ScratchDirectoryTest {};

// sha256sum's digest of every path, from one run of the real program: "<hex>  <path>" per line.
std::map<std::string, std::string> sha256sum_digests(const std::filesystem::path& directory) {
  std::map<std::string, std::string> digests;
  const swesph::testing::CommandOutcome sha256sum =
      swesph::testing::run_command("cd " + swesph::testing::quoted(directory) + " && /usr/bin/sha256sum -- *");
  EXPECT_EQ(sha256sum.exit_code, 0) << "sha256sum failed:\n" << sha256sum.output;
  std::istringstream lines(sha256sum.output);
  std::string digest, name;
  while (lines >> digest >> name) digests[name] = digest;
  return digests;
}

// A case file as the run reads it, with non-ASCII and binary bytes so that no text-mode translation can hide.
TEST_F(Sha256File, MatchesSha256sumOnACaseFile) {
  std::string bytes = "[scene]\nname = \"M\xC3\xBCller's dam break\"\r\n[particles]\ncount = 2000\n";
  for (int value = 0; value < 256; ++value) bytes.push_back(static_cast<char>(value));
  for (int repeat = 0; repeat < 12; ++repeat) bytes += bytes;  // ~1.3 MB: many 64 KiB read blocks
  const std::filesystem::path path = output_dir_ / "case.toml";
  std::ofstream(path, std::ios::binary) << bytes;

  const std::map<std::string, std::string> expected = sha256sum_digests(output_dir_);
  ASSERT_EQ(expected.count("case.toml"), 1u);
  EXPECT_EQ(sha256_file_hex(path), expected.at("case.toml"));
  EXPECT_EQ(sha256_hex(bytes), expected.at("case.toml"));
}

// Padding is where hand-written digests go wrong: every length from 0 to 200 bytes crosses the 55/56-byte edge
// (length field fits / does not fit) and the 64-byte block edge of the first three blocks.
TEST_F(Sha256File, MatchesSha256sumAtEveryLengthAcrossTheBlockEdges) {
  for (std::size_t length = 0; length <= 200; ++length) {
    std::string bytes;
    for (std::size_t k = 0; k < length; ++k) bytes.push_back(static_cast<char>((k * 37 + length) % 256));
    std::ofstream(output_dir_ / ("length_" + std::to_string(length)), std::ios::binary) << bytes;
  }
  const std::map<std::string, std::string> expected = sha256sum_digests(output_dir_);
  ASSERT_EQ(expected.size(), 201u);
  for (std::size_t length = 0; length <= 200; ++length) {
    const std::string name = "length_" + std::to_string(length);
    EXPECT_EQ(sha256_file_hex(output_dir_ / name), expected.at(name)) << name;
  }
}

TEST_F(Sha256File, UnreadableFileThrowsNamingTheFile) {
  for (const std::filesystem::path& path : {output_dir_ / "missing.toml", output_dir_}) {
    try {
      sha256_file_hex(path);
      ADD_FAILURE() << "hashing " << path << " must throw";
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
    }
  }
}

}  // namespace
