// The removal input format: decoding any bytes, encoding canonical ones.
#include "fuzz/removal_input.h"

#include <algorithm>

#include "fuzz/byte_reader.h"

namespace cautery::fuzz {

bool decode(const RemovalFormat& format, const std::uint8_t* data, std::size_t size,
            RemovalInput& out) {
    ByteReader in(data, size);
    if (size < 1 + format.header_size || in.u8() != format.version) return false;
    for (std::size_t i = 0; i < format.header_size; ++i) out.header[i] = in.u8();
    out.num_ops = 0;
    const std::size_t max_ops = std::min(format.max_ops, kMaxOps);
    while (out.num_ops < max_ops && !in.empty()) {
        RemovalOp& op = out.ops[out.num_ops++];
        op = RemovalOp{};
        op.kind = static_cast<OpKind>(in.u8() % kNumOpKinds);
        switch (op.kind) {
            case OpKind::remove_kth:
                op.k[0] = in.u16();
                op.options = in.u8();
                break;
            case OpKind::cautery:
                for (auto& b : op.xyzr) b = in.u8();
                op.options = in.u8();
                break;
            case OpKind::batch:
                op.count = static_cast<std::uint8_t>(1 + in.u8() % kMaxBatch);
                for (std::size_t i = 0; i < op.count; ++i) op.k[i] = in.u16();
                break;
            case OpKind::single: op.k[0] = in.u16(); break;
            case OpKind::undo: break;
        }
    }
    return true;
}

std::size_t encode_op(const RemovalOp& op, std::uint8_t* out) {
    std::size_t n = 0;
    const auto put16 = [&](std::uint16_t v) {
        out[n++] = static_cast<std::uint8_t>(v & 0xFF);
        out[n++] = static_cast<std::uint8_t>(v >> 8);
    };
    out[n++] = static_cast<std::uint8_t>(op.kind);
    switch (op.kind) {
        case OpKind::remove_kth:
            put16(op.k[0]);
            out[n++] = op.options;
            break;
        case OpKind::cautery:
            for (auto b : op.xyzr) out[n++] = b;
            out[n++] = op.options;
            break;
        case OpKind::batch: {
            const std::size_t count = std::clamp<std::size_t>(op.count, 1, kMaxBatch);
            out[n++] = static_cast<std::uint8_t>(count - 1);
            for (std::size_t i = 0; i < count; ++i) put16(op.k[i]);
            break;
        }
        case OpKind::single: put16(op.k[0]); break;
        case OpKind::undo: break;
    }
    return n;
}

std::size_t encode(const RemovalFormat& format, const RemovalInput& in, std::uint8_t* out,
                   std::size_t capacity) {
    if (capacity < 1 + format.header_size) return 0;
    std::size_t n = 0;
    out[n++] = format.version;
    for (std::size_t i = 0; i < format.header_size; ++i) out[n++] = in.header[i];
    std::uint8_t op_bytes[kMaxOpBytes];
    for (std::size_t i = 0; i < std::min({in.num_ops, format.max_ops, kMaxOps}); ++i) {
        const std::size_t m = encode_op(in.ops[i], op_bytes);
        if (n + m > capacity) break;
        std::copy(op_bytes, op_bytes + m, out + n);
        n += m;
    }
    return n;
}

}  // namespace cautery::fuzz
