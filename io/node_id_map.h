// Internal: maps the node ids a file uses (any 64-bit integers, in any order) to dense
// 0-based indices in file order. Consecutive ids, the common case, need no hash table.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>

namespace cautery::io_detail {

class NodeIdMap {
   public:
    //! \brief Gives `id` the next index (size()). False, and no change, if `id` is known.
    bool add(std::int64_t id) {
        if (count_ == 0) {
            first_ = id;
            count_ = 1;
            return true;
        }
        if (dense_) {
            // Modular difference: a bijection between ids and indices, overflow included.
            const std::uint64_t index =
                static_cast<std::uint64_t>(id) - static_cast<std::uint64_t>(first_);
            if (index < count_) return false;
            if (index == count_) {
                ++count_;
                return true;
            }
            to_hash();
        }
        if (!map_.emplace(id, static_cast<std::uint32_t>(count_)).second) return false;
        ++count_;
        return true;
    }

    //! \brief The index of `id`, if it was added.
    [[nodiscard]] std::optional<std::uint32_t> find(std::int64_t id) const {
        if (dense_) {
            const std::uint64_t index =
                static_cast<std::uint64_t>(id) - static_cast<std::uint64_t>(first_);
            if (index < count_) return static_cast<std::uint32_t>(index);
            return std::nullopt;
        }
        const auto it = map_.find(id);
        if (it == map_.end()) return std::nullopt;
        return it->second;
    }

    [[nodiscard]] std::size_t size() const noexcept { return count_; }

   private:
    void to_hash() {
        map_.reserve(count_ * 2);
        for (std::uint64_t i = 0; i < count_; ++i)
            map_.emplace(static_cast<std::int64_t>(static_cast<std::uint64_t>(first_) + i),
                         static_cast<std::uint32_t>(i));
        dense_ = false;
    }

    bool dense_ = true;  // ids so far are first_, first_ + 1, ...
    std::int64_t first_ = 0;
    std::uint64_t count_ = 0;
    std::unordered_map<std::int64_t, std::uint32_t> map_;
};

}  // namespace cautery::io_detail
