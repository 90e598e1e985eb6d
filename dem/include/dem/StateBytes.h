#pragma once
// The bytes an observer keeps in a checkpoint (Observer::on_checkpoint / on_restart): plain
// values, vectors of trivially copyable values and strings, written in order and read back in
// the same order. The reader never reads past its end: a short or damaged state makes every
// later read fail, and ok() says so.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace plowshare::dem {

class StateWriter {
 public:
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  template <typename T>
  void put(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(std::uint64_t(values.size()));
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void put(const std::string& text) {
    put(std::uint64_t(text.size()));
    bytes_.append(text);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class StateReader {
 public:
  explicit StateReader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  bool get(T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (!take(sizeof value)) return false;
    std::memcpy(&value, bytes_.data() + at_ - sizeof value, sizeof value);
    return true;
  }
  template <typename T>
  bool get(std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::uint64_t n = 0;
    if (!get(n) || n > (bytes_.size() - at_) / (sizeof(T) > 0 ? sizeof(T) : 1)) return fail();
    values.resize(n);
    if (!take(n * sizeof(T))) return false;
    if (n > 0) std::memcpy(values.data(), bytes_.data() + at_ - n * sizeof(T), n * sizeof(T));
    return true;
  }
  bool get(std::string& text) {
    std::uint64_t n = 0;
    if (!get(n) || n > bytes_.size() - at_) return fail();
    text.assign(bytes_, at_, n);
    at_ += n;
    return true;
  }
  bool ok() const { return ok_; }
  bool at_end() const { return ok_ && at_ == bytes_.size(); }

 private:
  bool take(std::size_t n) {
    if (!ok_ || n > bytes_.size() - at_) return fail();
    at_ += n;
    return true;
  }
  bool fail() {
    ok_ = false;
    return false;
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

}  // namespace plowshare::dem
