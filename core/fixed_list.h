// A list of at most N values held in the object itself: the few surface vertices and edges a
// classification names (a tet has 4 vertices and 6 edges). Trivially copyable when T is, so a
// Plan that carries one is built, moved and destroyed without touching the heap; building an
// empty one is one store (the slots are not initialized). It reads like a std::vector for what
// callers do with it: iterate, index, size, compare.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "core/assert.h"

namespace cautery {

template <class T, std::size_t N>
class FixedList {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                  "FixedList holds plain values: its slots are copied as bytes, never destroyed");

   public:
    using value_type = T;
    using const_iterator = const T*;

    static constexpr std::size_t capacity() { return N; }

    //! \pre size() < N.
    void push_back(const T& value) {
        CAUTERY_ASSERT(size_ < N, "FixedList is full");
        slots_.values[size_++] = value;
    }
    template <class... Args>
    void emplace_back(Args&&... args) {
        push_back(T(static_cast<Args&&>(args)...));
    }
    void clear() { size_ = 0; }

    [[nodiscard]] std::size_t size() const { return size_; }
    [[nodiscard]] bool empty() const { return size_ == 0; }
    [[nodiscard]] const T* data() const { return slots_.values; }
    [[nodiscard]] const T* begin() const { return slots_.values; }
    [[nodiscard]] const T* end() const { return slots_.values + size_; }
    [[nodiscard]] const T& front() const { return (*this)[0]; }
    //! \pre i < size().
    [[nodiscard]] const T& operator[](std::size_t i) const {
        CAUTERY_ASSERT(i < size_, "FixedList index out of range");
        return slots_.values[i];
    }

    friend bool operator==(const FixedList& x, const FixedList& y) {
        return std::equal(x.begin(), x.end(), y.begin(), y.end());
    }

   private:
    // The slots past size() are never read, so they are left uninitialized: in a union, T's
    // default constructor (the ids default to invalid) does not run for them. Held as a
    // std::array they were set to invalid at every construction (a Plan holds two FixedLists:
    // ten of its stores per solve), and as `{}` zeroed first (a rep stos over the whole Plan).
    union Slots {
        Slots() {}
        T values[N];
    };
    Slots slots_;
    std::uint8_t size_ = 0;
};

}  // namespace cautery
