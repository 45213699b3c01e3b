// The structure-aware mutator of the removal inputs (see removal_mutator.h).
#include "fuzz/removal_mutator.h"

#include <algorithm>
#include <array>

#include "core/split_mix64.h"

namespace cautery::fuzz {

namespace {

using Rng = SplitMix64;

std::size_t below(Rng& rng, std::size_t n) { return n == 0 ? 0 : rng.below(n); }
std::uint64_t bits(Rng& rng) { return rng.next(); }
bool one_in(Rng& rng, std::size_t n) { return below(rng, n) == 0; }

//! A k for "the k-th alive tet": anywhere (the whole u16 range, taken modulo the alive count),
//! small (the first tets in id order), or near another operation's k (a nearby tet id).
std::uint16_t random_k(Rng& rng, const RemovalInput& in) {
    switch (below(rng, 4)) {
        case 0: return static_cast<std::uint16_t>(below(rng, 64));
        case 1:
            if (in.num_ops > 0) {
                const RemovalOp& other = in.ops[below(rng, in.num_ops)];
                return static_cast<std::uint16_t>(other.k[0] + below(rng, 9) - 4);
            }
            [[fallthrough]];
        default: return static_cast<std::uint16_t>(bits(rng));
    }
}

//! The solver options byte: the defaults often, one bit, or anything.
std::uint8_t random_options(Rng& rng) {
    switch (below(rng, 3)) {
        case 0: return 0;
        case 1: return static_cast<std::uint8_t>(1u << below(rng, 8));
        default: return static_cast<std::uint8_t>(bits(rng));
    }
}

RemovalOp random_op(Rng& rng, const RemovalInput& in) {
    static constexpr std::array<OpKind, 20> kKinds = {
        OpKind::remove_kth, OpKind::remove_kth, OpKind::remove_kth, OpKind::remove_kth,
        OpKind::remove_kth, OpKind::remove_kth, OpKind::remove_kth, OpKind::cautery,
        OpKind::cautery,    OpKind::cautery,    OpKind::cautery,    OpKind::batch,
        OpKind::batch,      OpKind::batch,      OpKind::single,     OpKind::single,
        OpKind::single,     OpKind::undo,       OpKind::undo,       OpKind::undo};
    RemovalOp op;
    op.kind = kKinds[below(rng, kKinds.size())];
    op.options = random_options(rng);
    op.count = static_cast<std::uint8_t>(1 + below(rng, kMaxBatch));
    for (std::size_t i = 0; i < op.count; ++i) op.k[i] = random_k(rng, in);
    for (auto& b : op.xyzr) b = static_cast<std::uint8_t>(bits(rng));
    op.xyzr[3] = static_cast<std::uint8_t>(below(rng, 96));  // radii up to ~10% of the diagonal
    if (op.kind != OpKind::batch) op.count = 1;
    return op;
}

//! Zeroes what the kind does not read, so that equal meaning is equal value.
void normalise(RemovalOp& op) {
    if (op.kind != OpKind::batch) op.count = 1;
    op.count = static_cast<std::uint8_t>(std::clamp<std::size_t>(op.count, 1, kMaxBatch));
    const bool has_k =
        op.kind == OpKind::remove_kth || op.kind == OpKind::single || op.kind == OpKind::batch;
    for (std::size_t i = has_k ? op.count : 0; i < kMaxBatch; ++i) op.k[i] = 0;
    if (op.kind != OpKind::cautery) op.xyzr = {};
    if (op.kind != OpKind::remove_kth && op.kind != OpKind::cautery) op.options = 0;
}

std::uint8_t nudge8(Rng& rng, std::uint8_t v, std::size_t spread) {
    const int d = static_cast<int>(below(rng, 2 * spread + 1)) - static_cast<int>(spread);
    return static_cast<std::uint8_t>(std::clamp(v + d, 0, 255));
}

//! One argument of `op` changed a little or entirely.
void tweak(Rng& rng, RemovalOp& op, const RemovalInput& in) {
    switch (op.kind) {
        case OpKind::remove_kth:
        case OpKind::single:
        case OpKind::batch: {
            if (op.kind == OpKind::remove_kth && one_in(rng, 3)) {
                op.options = one_in(rng, 2)
                                 ? static_cast<std::uint8_t>(op.options ^ (1u << below(rng, 8)))
                                 : random_options(rng);
                return;
            }
            if (op.kind == OpKind::batch && one_in(rng, 4)) {
                op.count = static_cast<std::uint8_t>(1 + below(rng, kMaxBatch));
                for (std::size_t i = 0; i < op.count; ++i)
                    if (op.k[i] == 0) op.k[i] = random_k(rng, in);
                return;
            }
            std::uint16_t& k = op.k[below(rng, op.count)];
            if (one_in(rng, 2)) {  // a neighbouring tet in id order
                const std::size_t step = 1 + below(rng, 4);
                k = static_cast<std::uint16_t>(one_in(rng, 2) ? k + step : k - step);
            } else {
                k = random_k(rng, in);
            }
            return;
        }
        case OpKind::cautery: {
            const std::size_t which = below(rng, 5);
            if (which == 4) {
                op.options = one_in(rng, 2)
                                 ? static_cast<std::uint8_t>(op.options ^ (1u << below(rng, 8)))
                                 : random_options(rng);
            } else if (one_in(rng, 4)) {
                op.xyzr[which] = static_cast<std::uint8_t>(bits(rng));
            } else {
                op.xyzr[which] = nudge8(rng, op.xyzr[which], which == 3 ? 8 : 16);
            }
            return;
        }
        case OpKind::undo: op = random_op(rng, in); return;
    }
}

void insert_op(RemovalInput& in, std::size_t at, const RemovalOp& op, std::size_t max_ops) {
    if (in.num_ops >= max_ops) return;
    at = std::min(at, in.num_ops);
    std::copy_backward(in.ops.begin() + static_cast<std::ptrdiff_t>(at),
                       in.ops.begin() + static_cast<std::ptrdiff_t>(in.num_ops),
                       in.ops.begin() + static_cast<std::ptrdiff_t>(in.num_ops + 1));
    in.ops[at] = op;
    ++in.num_ops;
}

void erase_ops(RemovalInput& in, std::size_t at, std::size_t n) {
    if (at >= in.num_ops) return;
    n = std::min(n, in.num_ops - at);
    std::copy(in.ops.begin() + static_cast<std::ptrdiff_t>(at + n),
              in.ops.begin() + static_cast<std::ptrdiff_t>(in.num_ops),
              in.ops.begin() + static_cast<std::ptrdiff_t>(at));
    in.num_ops -= n;
}

//! One structural change; false when it could not apply (the caller picks another).
bool mutate_once(Rng& rng, const RemovalFormat& format, RemovalInput& in, ByteMutator bytes) {
    const std::size_t max_ops = std::min(format.max_ops, kMaxOps);
    const std::size_t n = in.num_ops;
    const std::size_t roll = below(rng, 100);
    if (roll < 40) {  // nudge an argument
        if (n == 0) return false;
        RemovalOp& op = in.ops[below(rng, n)];
        tweak(rng, op, in);
        normalise(op);
        return true;
    }
    if (roll < 55) {  // a new operation anywhere
        if (n >= max_ops) return false;
        insert_op(in, below(rng, n + 1), random_op(rng, in), max_ops);
        return true;
    }
    if (roll < 65) {  // drop one or a few
        if (n == 0) return false;
        erase_ops(in, below(rng, n), one_in(rng, 4) ? 1 + below(rng, 4) : 1);
        return true;
    }
    if (roll < 72) {  // repeat one (the same removal again, or the next tet of a sweep)
        if (n == 0 || n >= max_ops) return false;
        const std::size_t i = below(rng, n);
        RemovalOp copy = in.ops[i];
        if (one_in(rng, 2)) tweak(rng, copy, in);
        normalise(copy);
        insert_op(in, i + 1, copy, max_ops);
        return true;
    }
    if (roll < 77) {  // move one elsewhere
        if (n < 2) return false;
        const std::size_t from = below(rng, n);
        const RemovalOp op = in.ops[from];
        erase_ops(in, from, 1);
        insert_op(in, below(rng, n), op, max_ops);
        return true;
    }
    if (roll < 85) {  // another kind, the arguments kept where they mean something
        if (n == 0) return false;
        RemovalOp& op = in.ops[below(rng, n)];
        const RemovalOp fresh = random_op(rng, in);
        if (fresh.kind == op.kind) return false;
        const std::uint16_t k0 = op.k[0];
        const std::uint8_t options = op.options;
        op = fresh;
        op.k[0] = k0;
        if (op.kind == OpKind::remove_kth || op.kind == OpKind::cautery) op.options = options;
        normalise(op);
        return true;
    }
    if (roll < 89) {  // the header: another mesh (or period)
        if (format.header_size == 0) return false;
        const std::size_t i = below(rng, format.header_size);
        in.header[i] =
            one_in(rng, 2) ? nudge8(rng, in.header[i], 2) : static_cast<std::uint8_t>(bits(rng));
        return true;
    }
    if (roll < 95) {  // copy a block of operations to another place
        if (n < 2) return false;
        const std::size_t from = below(rng, n),
                          len = 1 + below(rng, std::min<std::size_t>(n - from, 6));
        std::array<RemovalOp, 6> block{};
        std::copy_n(in.ops.begin() + static_cast<std::ptrdiff_t>(from), len, block.begin());
        std::size_t at = below(rng, n + 1);
        for (std::size_t i = 0; i < len && in.num_ops < max_ops; ++i)
            insert_op(in, at++, block[i], max_ops);
        return true;
    }
    // Bytes: libFuzzer's own mutator on the operations' encoding, decoded again below.
    if (bytes == nullptr || n == 0) return false;
    std::array<std::uint8_t, kMaxOps * kMaxOpBytes + 16> buf{};
    std::size_t size = 0;
    for (std::size_t i = 0; i < n; ++i) size += encode_op(in.ops[i], buf.data() + size);
    const std::size_t limit = std::min(buf.size(), size + 16);
    size = bytes(buf.data(), size, limit);
    RemovalFormat ops_only = format;
    ops_only.header_size = 0;
    std::array<std::uint8_t, kMaxOps * kMaxOpBytes + 17> with_version{};
    with_version[0] = format.version;
    std::copy_n(buf.begin(), std::min(size, buf.size()), with_version.begin() + 1);
    const auto header = in.header;
    if (!decode(ops_only, with_version.data(), 1 + std::min(size, buf.size()), in)) return false;
    in.header = header;
    return true;
}

}  // namespace

std::size_t mutate_removal_input(const RemovalFormat& format, std::uint8_t* data, std::size_t size,
                                 std::size_t max_size, unsigned seed, ByteMutator bytes) {
    Rng rng(seed);
    static RemovalInput in;
    if (!decode(format, data, size, in)) {  // another version, or too short: start afresh
        in = RemovalInput{};
        for (std::size_t i = 0; i < format.header_size; ++i)
            in.header[i] = static_cast<std::uint8_t>(bits(rng));
        in.num_ops = 0;
    }
    for (std::size_t i = 0; i < in.num_ops; ++i) normalise(in.ops[i]);
    const RemovalInput before = in;
    const std::size_t changes = one_in(rng, 3) ? 2 : 1;
    for (std::size_t done = 0, tries = 0; done < changes && tries < 16; ++tries)
        if (mutate_once(rng, format, in, bytes)) ++done;
    if (in.num_ops == before.num_ops &&
        std::equal(in.ops.begin(), in.ops.begin() + static_cast<std::ptrdiff_t>(in.num_ops),
                   before.ops.begin()) &&
        in.header == before.header) {
        // Nothing changed (every try refused): at least one new operation.
        if (in.num_ops < std::min(format.max_ops, kMaxOps))
            insert_op(in, in.num_ops, random_op(rng, in), format.max_ops);
        else
            tweak(rng, in.ops[below(rng, in.num_ops)], in);
    }
    const std::size_t written = encode(format, in, data, max_size);
    return written > 0 ? written : std::min(size, max_size);
}

std::size_t cross_over_removal_inputs(const RemovalFormat& format, const std::uint8_t* data1,
                                      std::size_t size1, const std::uint8_t* data2,
                                      std::size_t size2, std::uint8_t* out,
                                      std::size_t max_out_size, unsigned seed) {
    static RemovalInput a, b;
    if (!decode(format, data1, size1, a) || !decode(format, data2, size2, b)) return 0;
    Rng rng(seed);
    const std::size_t max_ops = std::min(format.max_ops, kMaxOps);
    // a's first `keep` operations, then `len` of b's from `from`, then a's rest when it fits.
    const std::size_t keep = below(rng, a.num_ops + 1);
    const std::size_t from = below(rng, b.num_ops + 1);
    const std::size_t len = below(rng, b.num_ops - from + 1);
    static RemovalInput child;
    child.header = a.header;
    child.num_ops = 0;
    const auto push = [&](const RemovalOp& op) {
        if (child.num_ops < max_ops) child.ops[child.num_ops++] = op;
    };
    for (std::size_t i = 0; i < keep; ++i) push(a.ops[i]);
    for (std::size_t i = from; i < from + len; ++i) push(b.ops[i]);
    if (one_in(rng, 2))
        for (std::size_t i = keep; i < a.num_ops; ++i) push(a.ops[i]);
    return encode(format, child, out, max_out_size);
}

}  // namespace cautery::fuzz
