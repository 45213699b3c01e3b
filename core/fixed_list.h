// A list of at most N values held in the object itself: the few surface vertices and edges a
// classification names (a tet has 4 vertices and 6 edges). Trivially copyable when T is, so a
// Plan that carries one is built, moved and destroyed without touching the heap. It reads like
// a std::vector for what callers do with it: iterate, index, size, compare.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "core/assert.h"

namespace cautery {

template <class T, std::size_t N>
class FixedList {
   public:
    using value_type = T;
    using const_iterator = const T*;

    static constexpr std::size_t capacity() { return N; }

    //! \pre size() < N.
    void push_back(const T& value) {
        CAUTERY_ASSERT(size_ < N, "FixedList is full");
        values_[size_++] = value;
    }
    template <class... Args>
    void emplace_back(Args&&... args) {
        push_back(T(static_cast<Args&&>(args)...));
    }
    void clear() { size_ = 0; }

    [[nodiscard]] std::size_t size() const { return size_; }
    [[nodiscard]] bool empty() const { return size_ == 0; }
    [[nodiscard]] const T* data() const { return values_.data(); }
    [[nodiscard]] const T* begin() const { return values_.data(); }
    [[nodiscard]] const T* end() const { return values_.data() + size_; }
    [[nodiscard]] const T& front() const { return (*this)[0]; }
    //! \pre i < size().
    [[nodiscard]] const T& operator[](std::size_t i) const {
        CAUTERY_ASSERT(i < size_, "FixedList index out of range");
        return values_[i];
    }

    friend bool operator==(const FixedList& x, const FixedList& y) {
        return std::equal(x.begin(), x.end(), y.begin(), y.end());
    }

   private:
    // Default-initialized, not value-initialized (`{}`): for the ids, which default to invalid,
    // `{}` would zero the array before setting it, and the compiler zeroed the whole Plan that
    // holds two of these (a rep stos of 176 bytes per solve).
    std::array<T, N> values_;
    std::uint8_t size_ = 0;
};

}  // namespace cautery
