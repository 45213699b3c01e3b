// Strong index types for the tetrahedral mesh: a VertexId and a TetId are distinct types over
// uint32_t, so mixing them up does not compile. Each has a named invalid value.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>

namespace cautery {

//! \brief A 32-bit index tagged with the kind of element it names.
template <class Tag>
class StrongId {
   public:
    using value_type = std::uint32_t;
    static constexpr value_type kInvalidValue = std::numeric_limits<value_type>::max();

    constexpr StrongId() = default;
    constexpr explicit StrongId(value_type v) : value_(v) {}

    [[nodiscard]] constexpr value_type value() const { return value_; }
    [[nodiscard]] constexpr bool valid() const { return value_ != kInvalidValue; }
    [[nodiscard]] static constexpr StrongId invalid() { return StrongId(); }

    friend constexpr bool operator==(StrongId a, StrongId b) = default;
    friend constexpr auto operator<=>(StrongId a, StrongId b) = default;

   private:
    value_type value_ = kInvalidValue;
};

struct VertexTag {};
struct TetTag {};

using VertexId = StrongId<VertexTag>;
using TetId = StrongId<TetTag>;

inline constexpr VertexId kNoVertex = VertexId::invalid();
inline constexpr TetId kNoTet = TetId::invalid();

}  // namespace cautery

template <class Tag>
struct std::hash<cautery::StrongId<Tag>> {
    std::size_t operator()(cautery::StrongId<Tag> id) const noexcept {
        return std::hash<std::uint32_t>()(id.value());
    }
};
