#pragma once
// A minimal non-owning view of contiguous elements (C++17 has no std::span).

#include <cassert>
#include <cstddef>
#include <vector>

namespace ivrl {

template <class T>
class Span {
 public:
  constexpr Span() = default;
  constexpr Span(T* data, std::size_t size) : data_(data), size_(size) {}
  template <class U>
  Span(std::vector<U>& values) : data_(values.data()), size_(values.size()) {}  // NOLINT: implicit by design
  template <class U>
  Span(const std::vector<U>& values) : data_(values.data()), size_(values.size()) {}  // NOLINT

  constexpr T* data() const { return data_; }
  constexpr std::size_t size() const { return size_; }
  constexpr bool empty() const { return size_ == 0; }
  constexpr T& operator[](std::size_t i) const {
    assert(i < size_);
    return data_[i];
  }
  constexpr T* begin() const { return data_; }
  constexpr T* end() const { return data_ + size_; }
  /// Elements [offset, offset + count).
  constexpr Span subspan(std::size_t offset, std::size_t count) const {
    assert(offset + count <= size_);
    return Span(data_ + offset, count);
  }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace ivrl
