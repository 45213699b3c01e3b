// IdMarks: a round starts with nothing marked, whatever earlier rounds marked; values are kept
// per id within a round; the array grows to the ids asked for.
#include "core/id_marks.h"

#include <gtest/gtest.h>

#include "core/ids.h"

namespace cautery {
namespace {

TEST(IdMarks, ARoundStartsClearAndKeepsItsValues) {
    IdMarks<TetId> marks;
    marks.clear(10);
    for (std::uint32_t i = 0; i < 10; ++i) EXPECT_FALSE(marks.marked(TetId(i)));
    marks.mark(TetId(3), 7);
    marks.mark(TetId(9), 2);
    EXPECT_TRUE(marks.marked(TetId(3)));
    EXPECT_TRUE(marks.marked(TetId(9)));
    EXPECT_FALSE(marks.marked(TetId(4)));
    EXPECT_EQ(marks.value(TetId(3)), 7u);
    EXPECT_EQ(marks.value(TetId(9)), 2u);
    marks.mark(TetId(3), 5);  // marked again: the last value
    EXPECT_EQ(marks.value(TetId(3)), 5u);

    marks.clear(10);  // a new round forgets the old one
    EXPECT_FALSE(marks.marked(TetId(3)));
    EXPECT_FALSE(marks.marked(TetId(9)));
    marks.mark(TetId(4), 1);
    EXPECT_TRUE(marks.marked(TetId(4)));
    EXPECT_FALSE(marks.marked(TetId(3)));
}

TEST(IdMarks, GrowsToTheIdsOfTheRound) {
    IdMarks<VertexId> marks;
    marks.clear(2);
    marks.mark(VertexId(1), 4);
    marks.clear(1000);  // larger: the new ids start unmarked, the old ones are forgotten
    for (std::uint32_t i = 0; i < 1000; ++i) EXPECT_FALSE(marks.marked(VertexId(i)));
    marks.mark(VertexId(999), 8);
    EXPECT_TRUE(marks.marked(VertexId(999)));
    EXPECT_EQ(marks.value(VertexId(999)), 8u);
    marks.clear(5);  // smaller: the array stays, nothing is marked
    EXPECT_FALSE(marks.marked(VertexId(1)));
    EXPECT_FALSE(marks.marked(VertexId(4)));
}

}  // namespace
}  // namespace cautery
