#pragma once
// 32-hex-digit tokens that look random but are unique by construction: the low 64 bits are a bijective
// mix of (kind, scene, index), the high 64 bits any mix of the same; both depend on the seed.
#include <array>
#include <cstdint>
#include <string>

namespace scoretrack::sim {

enum class TokenKind : std::uint8_t {
  category = 1,
  attribute,
  sensor,
  calibrated_sensor,
  ego_pose,
  log,
  scene,
  sample,
  sample_data,
  sample_annotation,
  instance,
  map,
};

class TokenFactory {
 public:
  explicit TokenFactory(std::uint64_t seed);
  // Tokens of the fixed vocabularies (category, attribute, sensor, map) do not depend on the seed.
  std::string make(TokenKind kind, std::uint64_t scene, std::uint64_t index) const;

 private:
  std::uint64_t key_hi_, key_lo_;
};

}  // namespace scoretrack::sim
