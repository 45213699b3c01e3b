// The removal targets' input as what it means: a version byte, a few header bytes (the mesh and,
// for removal_sequence, the full-check period) and a list of operations. decode() reads any byte
// string the way the targets always have (reads past the end give zeros); encode() writes the
// canonical bytes back. The targets run decode()'s operations and the structure-aware mutator
// (removal_mutator.h) edits them, so both read one definition of the format (fuzz/README.md).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace cautery::fuzz {

enum class OpKind : std::uint8_t { remove_kth, cautery, batch, single, undo };
inline constexpr std::size_t kNumOpKinds = 5;
inline constexpr std::size_t kMaxBatch = 6;  //!< tets in one batch operation

//! \brief One operation. Which fields count depends on the kind: `k[0]` for remove_kth and
//! single, `k[0..count)` for batch (count 1..kMaxBatch), `xyzr` for cautery; `options` (the
//! solver options byte) for remove_kth and cautery.
struct RemovalOp {
    OpKind kind = OpKind::undo;
    std::uint8_t count = 1;
    std::uint8_t options = 0;
    std::array<std::uint8_t, 4> xyzr{};
    std::array<std::uint16_t, kMaxBatch> k{};

    friend bool operator==(const RemovalOp&, const RemovalOp&) = default;
};

//! \brief A target's encoding: the version byte, how many header bytes follow it, and how many
//! operations are read at most (the rest of a longer input is ignored).
struct RemovalFormat {
    std::uint8_t version = 1;
    std::size_t header_size = 0;
    std::size_t max_ops = 0;
};

inline constexpr std::size_t kMaxHeader = 8;
inline constexpr std::size_t kMaxOps = 64;

//! \brief A decoded input; fixed capacity, so decoding allocates nothing.
struct RemovalInput {
    std::array<std::uint8_t, kMaxHeader> header{};
    std::size_t num_ops = 0;
    std::array<RemovalOp, kMaxOps> ops{};

    [[nodiscard]] std::span<const RemovalOp> operations() const { return {ops.data(), num_ops}; }
};

//! \brief Decodes `data`. False (the target returns -1) when it is shorter than the version and
//! header or starts with another version; otherwise every byte string decodes.
[[nodiscard]] bool decode(const RemovalFormat& format, const std::uint8_t* data, std::size_t size,
                          RemovalInput& out);

//! \brief The canonical bytes of one operation (at most 2 + 2 * kMaxBatch).
inline constexpr std::size_t kMaxOpBytes = 2 + 2 * kMaxBatch;
[[nodiscard]] std::size_t encode_op(const RemovalOp& op, std::uint8_t* out);

//! \brief Writes the version, header and as many whole operations as fit in `capacity` bytes;
//! returns the size written (0 when not even the header fits). decode(encode(x)) == x for every
//! x that decode() produced, up to the operations cut off by `capacity`.
[[nodiscard]] std::size_t encode(const RemovalFormat& format, const RemovalInput& in,
                                 std::uint8_t* out, std::size_t capacity);

}  // namespace cautery::fuzz
