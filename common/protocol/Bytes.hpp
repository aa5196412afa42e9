#pragma once
// Little-endian payload encoding. ByteReader checks every read against the payload size, so a
// short or garbled payload becomes a ProtocolError instead of a read past the buffer.
#include "Frame.hpp"

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace systole::protocol {

class ByteWriter {
public:
  template <typename T> void put(T value) {
    static_assert(std::is_arithmetic_v<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void putString(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  template <typename T> void putArray(std::span<const T> values) {
    static_assert(std::is_arithmetic_v<T>);
    put<std::uint64_t>(values.size());
    const auto* p = reinterpret_cast<const std::uint8_t*>(values.data());
    bytes_.insert(bytes_.end(), p, p + values.size_bytes());
  }
  /// Room for `n` more bytes, so one large array is copied once, not regrown.
  void reserve(std::size_t n) { bytes_.reserve(bytes_.size() + n); }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

private:
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
public:
  ByteReader(std::span<const std::uint8_t> bytes, std::string what)
      : bytes_(bytes), what_(std::move(what)) {}

  template <typename T> T get() {
    static_assert(std::is_arithmetic_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  std::string getString() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + offset_), n);
    offset_ += n;
    return s;
  }
  template <typename T> std::vector<T> getArray() {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - offset_) / sizeof(T)) fail("array length " + std::to_string(n));
    std::vector<T> values(n);
    if (n > 0) std::memcpy(values.data(), bytes_.data() + offset_, n * sizeof(T));
    offset_ += n * sizeof(T);
    return values;
  }
  /// Every message must be consumed exactly; trailing bytes mean a garbled or foreign payload.
  void expectEnd() const {
    if (offset_ != bytes_.size())
      throw ProtocolError("garbled " + what_ + " message: " +
                          std::to_string(bytes_.size() - offset_) + " unexpected trailing bytes");
  }

private:
  void need(std::size_t n) const {
    if (n > bytes_.size() - offset_) fail(std::to_string(n) + " more bytes");
  }
  [[noreturn]] void fail(const std::string& detail) const {
    throw ProtocolError("garbled " + what_ + " message: payload too short for " + detail);
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t offset_ = 0;
  std::string what_;
};

} // namespace systole::protocol
