#include "scoretrack/sim/tokens.hpp"

#include "scoretrack/sim/random.hpp"

namespace scoretrack::sim {
namespace {

// The splitmix64 finaliser: every step (xor-shift, odd multiply) is invertible, so it is a bijection.
constexpr std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

void hex64(std::uint64_t v, char* out) {
  static constexpr char kHex[] = "0123456789abcdef";
  for (int i = 15; i >= 0; --i) {
    out[i] = kHex[v & 15];
    v >>= 4;
  }
}

bool seed_independent(TokenKind kind) {
  return kind == TokenKind::category || kind == TokenKind::attribute || kind == TokenKind::sensor ||
         kind == TokenKind::map;
}

}  // namespace

TokenFactory::TokenFactory(std::uint64_t seed) {
  std::uint64_t state = seed;
  key_hi_ = splitmix64(state);
  key_lo_ = splitmix64(state);
}

std::string TokenFactory::make(TokenKind kind, std::uint64_t scene, std::uint64_t index) const {
  // kind: 8 bits, scene: 24 bits, index: 32 bits.
  const std::uint64_t id =
      (static_cast<std::uint64_t>(kind) << 56) | ((scene & 0xFFFFFFull) << 32) | (index & 0xFFFFFFFFull);
  const bool fixed = seed_independent(kind);
  const std::uint64_t lo = mix(id ^ (fixed ? 0x5C07E7AC4ull : key_lo_));
  const std::uint64_t hi = mix(mix(id + (fixed ? 0x71A3ull : key_hi_)));
  std::string token(32, '0');
  hex64(hi, token.data());
  hex64(lo, token.data() + 16);
  return token;
}

}  // namespace scoretrack::sim
