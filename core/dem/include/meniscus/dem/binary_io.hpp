#pragma once
// Minimal binary (de)serialisation of plain data for checkpoints: native endianness, a magic
// tag and version up front; a checkpoint is read back by the same build that wrote it.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace meniscus::dem {

// Plain values only: standard layout, no pointers (Eigen's fixed-size vectors qualify, though
// they are not formally trivially copyable).
template <typename T>
inline constexpr bool kPlainValue = std::is_standard_layout_v<T> && !std::is_pointer_v<T>;

class BinaryWriter {
 public:
  template <typename T>
  void put(const T& value) {
    static_assert(kPlainValue<T>);
    const char* p = reinterpret_cast<const char*>(&value);
    bytes_.append(p, sizeof(T));
  }
  template <typename T>
  void put_vector(const std::vector<T>& v) {
    static_assert(kPlainValue<T>);
    put<std::uint64_t>(v.size());
    // An empty vector's data() may be null, which neither append nor memcpy may be given.
    if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  // One field of a checkpoint: a plain value or a vector of them.
  template <typename T>
  void put_field(const T& value) {
    put(value);
  }
  template <typename T>
  void put_field(const std::vector<T>& values) {
    put_vector(values);
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.append(s);
  }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class BinaryReader {
 public:
  explicit BinaryReader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  T get() {
    static_assert(kPlainValue<T>);
    need(sizeof(T));
    T value;
    std::memcpy(static_cast<void*>(&value), bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  template <typename T>
  void get_vector(std::vector<T>& v) {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - pos_) / (sizeof(T) ? sizeof(T) : 1))
      throw std::runtime_error("checkpoint is truncated or corrupt (vector size)");
    v.resize(n);
    need(n * sizeof(T));
    if (n > 0) std::memcpy(static_cast<void*>(v.data()), bytes_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  // One field of a checkpoint, as put_field wrote it.
  template <typename T>
  void get_field(T& value) {
    value = get<T>();
  }
  template <typename T>
  void get_field(std::vector<T>& values) {
    get_vector(values);
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  bool at_end() const { return pos_ == bytes_.size(); }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - pos_ < n) throw std::runtime_error("checkpoint is truncated or corrupt");
  }
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace meniscus::dem
