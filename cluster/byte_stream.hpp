#pragma once
// The messages' bytes: numbers in the machine's own byte order (every rank is the same
// binary on the same architecture: mpi_world.hpp), strings as a length and their bytes. The
// reader checks every length against what is left and throws std::runtime_error
// "a malformed WHAT message" rather than read past the end.

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace hillray::cluster {

class ByteWriter {
 public:
  template <typename T>
  void put(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void putText(std::string_view text) {
    put<std::uint64_t>(text.size());
    bytes_.append(text);
  }
  void putRaw(const void* data, std::size_t size) { bytes_.append(static_cast<const char*>(data), size); }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  ByteReader(std::string_view bytes, const char* what) : bytes_(bytes), what_(what) {}

  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  std::string getText() {
    const auto size = get<std::uint64_t>();
    if (size > bytes_.size() - at_) fail();
    return std::string(take(static_cast<std::size_t>(size)), static_cast<std::size_t>(size));
  }
  void getRaw(void* data, std::size_t size) { std::memcpy(data, take(size), size); }
  std::size_t left() const { return bytes_.size() - at_; }
  // Throws unless every byte was read.
  void finish() const {
    if (at_ != bytes_.size()) fail();
  }

 private:
  const char* take(std::size_t size) {
    if (size > bytes_.size() - at_) fail();
    const char* data = bytes_.data() + at_;
    at_ += size;
    return data;
  }
  [[noreturn]] void fail() const { throw std::runtime_error(std::string("a malformed ") + what_ + " message"); }

  std::string_view bytes_;
  const char* what_;
  std::size_t at_ = 0;
};

}  // namespace hillray::cluster
