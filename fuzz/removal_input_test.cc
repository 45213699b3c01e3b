// The removal input format and its structure-aware mutator, on the real corpora: every corpus
// input survives an encode/decode round trip with the same operations, and every mutation of
// one decodes, fits, is canonical and changes something.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/removal_input.h"
#include "fuzz/removal_mutator.h"

namespace cautery::fuzz {
namespace {

namespace fs = std::filesystem;

constexpr RemovalFormat kSequence{1, 4, 48};  // as in removal_sequence.cc
constexpr RemovalFormat kFast{1, 1, 8};       // as in removal_fast.cc

std::vector<std::vector<std::uint8_t>> corpus(const std::string& target) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(std::string(CAUTERY_FUZZ_CORPUS) + "/" + target))
        if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<std::vector<std::uint8_t>> out;
    for (const auto& f : files) {
        std::ifstream in(f, std::ios::binary);
        out.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    return out;
}

bool same_ops(const RemovalInput& a, const RemovalInput& b, std::size_t header_size) {
    return a.num_ops == b.num_ops &&
           std::equal(a.header.begin(), a.header.begin() + static_cast<long>(header_size),
                      b.header.begin()) &&
           std::equal(a.ops.begin(), a.ops.begin() + static_cast<long>(a.num_ops), b.ops.begin());
}

// A byte mutator standing in for libFuzzer's: flips one byte.
std::size_t flip_one(std::uint8_t* data, std::size_t size, std::size_t) {
    if (size > 0) data[size / 2] ^= 0x5A;
    return size;
}

TEST(RemovalInput, DecodesTheHandWrittenEncoding) {
    // version, family 7, size 1, seed 0, period 3; remove #258 (options 0x05); cautery; a batch
    // of two (count byte 1 + 6 * 5 still means two); single #3; an undo written as 9 (9 % 5 == 4);
    // then a remove cut short: its missing bytes read as zeros.
    const std::vector<std::uint8_t> bytes = {1,    7, 1,  0, 3, 0, 2, 1, 5, 1, 10, 20, 30, 40,
                                             0x11, 2, 31, 4, 0, 5, 0, 3, 3, 0, 9,  0,  7};
    RemovalInput in;
    ASSERT_TRUE(decode(kSequence, bytes.data(), bytes.size(), in));
    EXPECT_EQ(in.header[0], 7);
    EXPECT_EQ(in.header[3], 3);
    ASSERT_EQ(in.num_ops, 6u);
    EXPECT_EQ(in.ops[0].kind, OpKind::remove_kth);
    EXPECT_EQ(in.ops[0].k[0], 258);
    EXPECT_EQ(in.ops[0].options, 5);
    EXPECT_EQ(in.ops[1].kind, OpKind::cautery);
    EXPECT_EQ(in.ops[1].xyzr[3], 40);
    EXPECT_EQ(in.ops[1].options, 0x11);
    EXPECT_EQ(in.ops[2].kind, OpKind::batch);
    EXPECT_EQ(in.ops[2].count, 2);
    EXPECT_EQ(in.ops[2].k[0], 4);
    EXPECT_EQ(in.ops[2].k[1], 5);
    EXPECT_EQ(in.ops[3].kind, OpKind::single);
    EXPECT_EQ(in.ops[3].k[0], 3);
    EXPECT_EQ(in.ops[4].kind, OpKind::undo);
    EXPECT_EQ(in.ops[5].kind, OpKind::remove_kth);
    EXPECT_EQ(in.ops[5].k[0], 7);
    EXPECT_EQ(in.ops[5].options, 0);
    // Another version, or too short for the header: not this encoding.
    const std::uint8_t v2[] = {2, 0, 0, 0, 0, 0};
    EXPECT_FALSE(decode(kSequence, v2, sizeof v2, in));
    EXPECT_FALSE(decode(kSequence, bytes.data(), 4, in));
    EXPECT_TRUE(decode(kSequence, bytes.data(), 5, in));
    EXPECT_EQ(in.num_ops, 0u);
}

TEST(RemovalInput, StopsAtTheOperationLimit) {
    std::vector<std::uint8_t> bytes = {1, 0};
    for (int i = 0; i < 20; ++i) bytes.push_back(4);  // twenty undos
    RemovalInput in;
    ASSERT_TRUE(decode(kFast, bytes.data(), bytes.size(), in));
    EXPECT_EQ(in.num_ops, kFast.max_ops);
    std::uint8_t out[64];
    EXPECT_EQ(encode(kFast, in, out, sizeof out), 2 + kFast.max_ops);
}

void expect_round_trips(const RemovalFormat& format, const std::string& target) {
    const auto inputs = corpus(target);
    ASSERT_FALSE(inputs.empty()) << target;
    std::size_t decoded = 0;
    for (const auto& bytes : inputs) {
        RemovalInput a, b;
        if (!decode(format, bytes.data(), bytes.size(), a)) continue;
        ++decoded;
        std::vector<std::uint8_t> out(bytes.size() + 64 * kMaxOpBytes);
        const std::size_t n = encode(format, a, out.data(), out.size());
        ASSERT_TRUE(decode(format, out.data(), n, b));
        EXPECT_TRUE(same_ops(a, b, format.header_size)) << target;
    }
    EXPECT_GT(decoded, inputs.size() / 2) << target;
}

TEST(RemovalInput, EveryCorpusInputRoundTrips) {
    expect_round_trips(kSequence, "removal_sequence");
    expect_round_trips(kFast, "removal_fast");
}

void expect_valid_mutations(const RemovalFormat& format, const std::string& target,
                            std::size_t max_size) {
    const auto inputs = corpus(target);
    ASSERT_FALSE(inputs.empty());
    std::size_t mutations = 0, unchanged = 0;
    unsigned seed = 1;
    for (const auto& bytes : inputs) {
        std::vector<std::uint8_t> data(bytes);
        for (int round = 0; round < 8; ++round) {
            RemovalInput before, after;
            const bool was_valid = decode(format, data.data(), data.size(), before);
            std::vector<std::uint8_t> buf(data);
            buf.resize(max_size);
            const std::size_t n =
                mutate_removal_input(format, buf.data(), std::min(data.size(), max_size), max_size,
                                     seed++, round % 4 == 3 ? flip_one : nullptr);
            ASSERT_LE(n, max_size);
            buf.resize(n);
            ASSERT_TRUE(decode(format, buf.data(), buf.size(), after)) << target;
            // Canonical: encoding what it decodes to gives the same bytes.
            std::vector<std::uint8_t> again(max_size);
            again.resize(encode(format, after, again.data(), again.size()));
            EXPECT_EQ(again, buf);
            ++mutations;
            if (was_valid && same_ops(before, after, format.header_size)) ++unchanged;
            data = buf;
        }
    }
    // A mutation that changes nothing is a wasted execution: allow very few.
    EXPECT_LT(unchanged * 50, mutations) << unchanged << " of " << mutations;
}

TEST(RemovalMutator, EveryMutationDecodesAndChangesSomething) {
    expect_valid_mutations(kSequence, "removal_sequence", 512);
    expect_valid_mutations(kFast, "removal_fast", 64);
}

TEST(RemovalMutator, CrossOverTakesOperationsFromBothParents) {
    const auto inputs = corpus("removal_fast");
    ASSERT_GE(inputs.size(), 2u);
    std::size_t from_both = 0;
    for (unsigned seed = 1; seed <= 200; ++seed) {
        const auto& a = inputs[seed % inputs.size()];
        const auto& b = inputs[(seed * 7 + 3) % inputs.size()];
        std::uint8_t out[64];
        const std::size_t n =
            cross_over_removal_inputs(kFast, a.data(), a.size(), b.data(), b.size(), out, 64, seed);
        RemovalInput child, pa, pb;
        ASSERT_TRUE(decode(kFast, out, n, child));
        ASSERT_TRUE(decode(kFast, a.data(), a.size(), pa));
        ASSERT_TRUE(decode(kFast, b.data(), b.size(), pb));
        EXPECT_EQ(child.header[0], pa.header[0]);
        bool has_a = false, has_b = false;
        for (std::size_t i = 0; i < child.num_ops; ++i) {
            has_a |= std::find(pa.ops.begin(), pa.ops.begin() + static_cast<long>(pa.num_ops),
                               child.ops[i]) != pa.ops.begin() + static_cast<long>(pa.num_ops);
            has_b |= std::find(pb.ops.begin(), pb.ops.begin() + static_cast<long>(pb.num_ops),
                               child.ops[i]) != pb.ops.begin() + static_cast<long>(pb.num_ops);
        }
        if (has_a && has_b) ++from_both;
    }
    EXPECT_GT(from_both, 50u);
}

}  // namespace
}  // namespace cautery::fuzz
