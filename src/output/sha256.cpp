// SHA-256 as specified in FIPS 180-4: padding (section 5.1.1), the message schedule and compression function
// (section 6.2.2) with the constants of section 4.2.2 and the initial hash value of section 5.3.3. Messages are
// hashed incrementally, one 64-byte block at a time, so that a file is streamed rather than loaded.
#include "output/sha256.hpp"

#include <fmt/format.h>

#include <array>
#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace swesph {

namespace {

// The first 32 bits of the fractional parts of the cube roots of the first 64 primes (FIPS 180-4 section 4.2.2).
constexpr std::array<std::uint32_t, 64> round_constants{
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2,
};

// The first 32 bits of the fractional parts of the square roots of the first 8 primes (section 5.3.3).
constexpr std::array<std::uint32_t, 8> initial_hash{
    0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19,
};

constexpr std::size_t block_bytes = 64;

// The six logical functions of section 4.1.2.
constexpr std::uint32_t choose(std::uint32_t x, std::uint32_t y, std::uint32_t z) { return (x & y) ^ (~x & z); }
constexpr std::uint32_t majority(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return (x & y) ^ (x & z) ^ (y & z);
}
constexpr std::uint32_t big_sigma0(std::uint32_t x) { return std::rotr(x, 2) ^ std::rotr(x, 13) ^ std::rotr(x, 22); }
constexpr std::uint32_t big_sigma1(std::uint32_t x) { return std::rotr(x, 6) ^ std::rotr(x, 11) ^ std::rotr(x, 25); }
constexpr std::uint32_t small_sigma0(std::uint32_t x) { return std::rotr(x, 7) ^ std::rotr(x, 18) ^ (x >> 3); }
constexpr std::uint32_t small_sigma1(std::uint32_t x) { return std::rotr(x, 17) ^ std::rotr(x, 19) ^ (x >> 10); }

class Sha256 {
 public:
  void update(std::string_view bytes) {
    message_bytes_ += bytes.size();
    for (const char c : bytes) {
      block_[block_fill_++] = static_cast<unsigned char>(c);
      if (block_fill_ == block_bytes) {
        compress_block();
        block_fill_ = 0;
      }
    }
  }

  // Pads the message (a 1 bit, zeros, then the message length in bits as a big-endian 64-bit integer, so that
  // the padded length is a multiple of 512 bits) and returns the digest as hex.
  std::string finish() {
    const std::uint64_t message_bits = message_bytes_ * 8;
    append_padding_byte(0x80);
    while (block_fill_ != block_bytes - 8) append_padding_byte(0x00);
    for (int shift = 56; shift >= 0; shift -= 8) append_padding_byte(static_cast<unsigned char>(message_bits >> shift));
    std::string hex;
    hex.reserve(64);
    for (const std::uint32_t word : hash_) hex += fmt::format("{:08x}", word);
    return hex;
  }

 private:
  void append_padding_byte(unsigned char byte) {
    block_[block_fill_++] = byte;
    if (block_fill_ == block_bytes) {
      compress_block();
      block_fill_ = 0;
    }
  }

  // Section 6.2.2: the message schedule, 64 rounds over the working variables a..h, and the new hash value.
  void compress_block() {
    std::array<std::uint32_t, 64> schedule{};
    for (std::size_t t = 0; t < 16; ++t) {  // the block's sixteen 32-bit words, big-endian
      schedule[t] = std::uint32_t{block_[4 * t]} << 24 | std::uint32_t{block_[4 * t + 1]} << 16 |
                    std::uint32_t{block_[4 * t + 2]} << 8 | std::uint32_t{block_[4 * t + 3]};
    }
    for (std::size_t t = 16; t < 64; ++t) {
      schedule[t] = small_sigma1(schedule[t - 2]) + schedule[t - 7] + small_sigma0(schedule[t - 15]) + schedule[t - 16];
    }
    auto [a, b, c, d, e, f, g, h] = hash_;
    for (std::size_t t = 0; t < 64; ++t) {
      const std::uint32_t t1 = h + big_sigma1(e) + choose(e, f, g) + round_constants[t] + schedule[t];
      const std::uint32_t t2 = big_sigma0(a) + majority(a, b, c);
      h = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    const std::array<std::uint32_t, 8> working{a, b, c, d, e, f, g, h};
    for (std::size_t i = 0; i < 8; ++i) hash_[i] += working[i];
  }

  std::array<std::uint32_t, 8> hash_ = initial_hash;
  std::array<unsigned char, block_bytes> block_{};
  std::size_t block_fill_ = 0;
  std::uint64_t message_bytes_ = 0;
};

struct ClosesFile {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

}  // namespace

std::string sha256_hex(std::string_view bytes) {
  Sha256 hasher;
  hasher.update(bytes);
  return hasher.finish();
}

std::string sha256_file_hex(const std::filesystem::path& path) {
  // C stdio rather than iostreams: ferror reliably reports a failed read (a directory, an I/O error), which an
  // ifstream would mostly report as an early end of file, giving the digest of a truncated file.
  const std::unique_ptr<std::FILE, ClosesFile> file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    throw std::runtime_error(
        fmt::format("cannot open '{}' to compute its SHA-256: {}", path.string(), std::strerror(errno)));
  }
  Sha256 hasher;
  std::array<char, 1 << 16> buffer;
  std::size_t read = 0;
  while ((read = std::fread(buffer.data(), 1, buffer.size(), file.get())) > 0) {
    hasher.update(std::string_view(buffer.data(), read));
  }
  if (std::ferror(file.get())) {
    throw std::runtime_error(
        fmt::format("cannot read '{}' to compute its SHA-256: {}", path.string(), std::strerror(errno)));
  }
  return hasher.finish();
}

}  // namespace swesph
