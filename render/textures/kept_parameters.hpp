#pragma once
// What a texture makes of its `parameters` at a hit, kept from one hit to the next on a thread:
// hits next to one another are mostly on the same object, so each need not read the list, check
// it and derive its numbers again (the solid textures' inverse scale and turbulence,
// solid_texture.cpp; a picture's pattern matrix, built and inverted, image_texture.cpp).
//
// The key is the parameters' bits (a -0 makes another matrix than a +0) with what else the
// value depends on (the texture, or the picture's projection), so a hit takes the value it
// would have made. Lists of more than `maxCount` numbers are not kept: they give the texture's
// defaults, and the caller makes them afresh.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hillray {

template <typename Key, typename Value>
class KeptFromParameters {
 public:
  static constexpr std::size_t maxCount = 4;

  // make(), or the value it gave last time when key and the parameters' bits are the same;
  // parameters.size() <= maxCount.
  template <typename Make>
  const Value& lookUp(const Key& key, const std::vector<double>& parameters, Make&& make) {
    if (!holds(key, parameters)) keep(key, parameters, make());
    return value_;
  }

  // Keeps `value` as what (key, parameters) make.
  void keep(const Key& key, const std::vector<double>& parameters, const Value& value) {
    valid_ = true;
    key_ = key;
    count_ = parameters.size();
    for (std::size_t i = 0; i < count_; ++i) bits_[i] = std::bit_cast<std::uint64_t>(parameters[i]);
    value_ = value;
  }

  const Value& value() const { return value_; }

  // Whether lookUp(key, parameters, ...) would give the kept value without making it.
  bool holds(const Key& key, const std::vector<double>& parameters) const {
    bool same = valid_ && key_ == key && count_ == parameters.size();
    for (std::size_t i = 0; same && i < count_; ++i) {
      same = bits_[i] == std::bit_cast<std::uint64_t>(parameters[i]);
    }
    return same;
  }

 private:
  bool valid_ = false;
  Key key_{};
  std::size_t count_ = 0;
  std::array<std::uint64_t, maxCount> bits_{};
  Value value_{};
};

}  // namespace hillray
