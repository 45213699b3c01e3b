// The tets of a plan: a short list of tet ids held in the list itself up to kInline of them, on
// the heap only beyond. A removable tet's plan holds one tet and the paper's remedies a handful,
// so a solve and its apply_plan() allocate nothing; only long lists (an undo of many plans)
// spill. It reads like a std::vector<TetId>: contiguous (it converts to a span), comparable with
// a vector, and convertible to one where a caller keeps the tets.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <memory>
#include <span>
#include <vector>

#include "core/ids.h"

namespace cautery {

class TetList {
   public:
    using value_type = TetId;
    using size_type = std::size_t;
    using difference_type = std::ptrdiff_t;
    using reference = TetId&;
    using const_reference = const TetId&;
    using pointer = TetId*;
    using const_pointer = const TetId*;
    using iterator = TetId*;
    using const_iterator = const TetId*;

    //! Tets held without an allocation.
    static constexpr std::size_t kInline = 8;

    TetList() = default;
    explicit TetList(std::span<const TetId> tets) { assign(tets.begin(), tets.end()); }
    TetList(const TetList& other) { assign(other.begin(), other.end()); }
    TetList(TetList&& other) noexcept { take(other); }
    ~TetList() = default;

    TetList& operator=(const TetList& other) {
        if (this != &other) assign(other.begin(), other.end());
        return *this;
    }
    TetList& operator=(TetList&& other) noexcept {
        if (this != &other) take(other);
        return *this;
    }
    TetList& operator=(const std::vector<TetId>& tets) {
        assign(tets.begin(), tets.end());
        return *this;
    }

    //! Replaces the contents by [first, last) (a range outside this list).
    template <class It>
    void assign(It first, It last) {
        const auto n = static_cast<std::size_t>(std::distance(first, last));
        size_ = 0;
        reserve(n);
        std::copy(first, last, data());
        size_ = static_cast<std::uint32_t>(n);
    }
    void push_back(TetId t) {
        if (size_ == capacity_) grow(2 * static_cast<std::size_t>(capacity_));
        data()[size_++] = t;
    }
    //! Inserts t before pos; returns where it went.
    iterator insert(const_iterator pos, TetId t) {
        const auto at = static_cast<std::size_t>(pos - begin());
        if (size_ == capacity_) grow(2 * static_cast<std::size_t>(capacity_));
        TetId* d = data();
        std::copy_backward(d + at, d + size_, d + size_ + 1);
        d[at] = t;
        ++size_;
        return d + at;
    }
    //! Removes [first, last).
    iterator erase(const_iterator first, const_iterator last) {
        TetId* d = data();
        const auto at = static_cast<std::size_t>(first - d);
        const auto n = static_cast<std::size_t>(last - first);
        std::copy(d + at + n, d + size_, d + at);
        size_ -= static_cast<std::uint32_t>(n);
        return d + at;
    }
    void clear() { size_ = 0; }
    void reserve(std::size_t n) {
        if (n > capacity_) grow(n);
    }

    [[nodiscard]] std::size_t size() const { return size_; }
    [[nodiscard]] bool empty() const { return size_ == 0; }
    [[nodiscard]] TetId* data() { return heap_ ? heap_.get() : inline_.tets; }
    [[nodiscard]] const TetId* data() const { return heap_ ? heap_.get() : inline_.tets; }
    [[nodiscard]] iterator begin() { return data(); }
    [[nodiscard]] iterator end() { return data() + size_; }
    [[nodiscard]] const_iterator begin() const { return data(); }
    [[nodiscard]] const_iterator end() const { return data() + size_; }
    [[nodiscard]] const_iterator cbegin() const { return begin(); }
    [[nodiscard]] const_iterator cend() const { return end(); }
    [[nodiscard]] TetId& operator[](std::size_t i) { return data()[i]; }
    [[nodiscard]] const TetId& operator[](std::size_t i) const { return data()[i]; }

    //! A copy as a vector, for callers that keep the tets (logs, reports). Implicit: Plan::tets
    //! was a vector, and callers hand it on as one.
    operator std::vector<TetId>() const { return std::vector<TetId>(begin(), end()); }

    friend bool operator==(const TetList& a, const TetList& b) {
        return std::equal(a.begin(), a.end(), b.begin(), b.end());
    }
    friend bool operator==(const TetList& a, const std::vector<TetId>& b) {
        return std::equal(a.begin(), a.end(), b.begin(), b.end());
    }

   private:
    //! Moves the tets to a heap buffer of n > size() slots (out of line: the cold path).
    void grow(std::size_t n);
    // Moves other's tets here (its heap buffer when it has one) and leaves it empty.
    void take(TetList& other) noexcept {
        if (other.heap_) {
            heap_ = std::move(other.heap_);
            capacity_ = other.capacity_;
        } else if (heap_) {
            // At most kInline tets: they fit in this list's heap buffer.
            std::copy(other.begin(), other.end(), heap_.get());
        } else {
            // The whole buffer, unset slots included: a fixed-size copy (two vector moves), not
            // a memmove call of size() tets.
            std::memcpy(&inline_, &other.inline_, sizeof inline_);
        }
        size_ = other.size_;
        other.size_ = 0;
        other.capacity_ = static_cast<std::uint32_t>(kInline);
    }

    // The inline buffer's slots past size() are never read, so they are left uninitialized (in
    // a union, TetId's default constructor does not run for them): an empty list is built with
    // three stores.
    union Inline {
        Inline() {}
        TetId tets[kInline];
    };
    Inline inline_;
    std::unique_ptr<TetId[]> heap_;
    std::uint32_t size_ = 0;
    std::uint32_t capacity_ = static_cast<std::uint32_t>(kInline);
};

}  // namespace cautery
