// Where a remedy (3.4.2, 3.4.3) hands the candidate sets it builds. A remedy only proposes sets
// in its own order; the sink decides what a candidate is worth (the solver tests it with 3.3.2
// and keeps the best under its criterion; a test may just record it). The sink's answers steer
// the remedy: a refused candidate makes it try its next alternative, and a sink may say that
// nothing larger can help, or that it takes nothing more.
#pragma once

#include <cstddef>

#include "core/plan.h"
#include "core/tet_set.h"

namespace cautery {

class CandidateSink {
   public:
    //! \brief A candidate set containing the target, found by `strategy`. Returns true when the
    //! sink keeps it (for the solver: it passed the set test and beats what it held). What the
    //! remedies call: the set stays theirs (they build candidates in buffers they reuse), and a
    //! sink that keeps it copies it.
    virtual bool consider(const TetSet& candidate, Strategy strategy) = 0;
    //! True when no candidate of `size` tets or more can beat what the sink keeps.
    [[nodiscard]] virtual bool settled_below(std::size_t size) const = 0;
    //! True when the sink takes no more candidates (a cap was reached): the remedy stops.
    [[nodiscard]] virtual bool stopped() const = 0;
    //! \brief Charges `units` of a remedy's own walk (core/work_units.h: walk_work()) against
    //! the sink's work cap, before the remedy does that work. False when the sink takes no more
    //! (it is stopped() from then on): the remedy stops. A sink without a cap takes it all.
    virtual bool charge(std::size_t /*units*/) { return !stopped(); }

    virtual ~CandidateSink() = default;
};

}  // namespace cautery
