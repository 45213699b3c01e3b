#include "core/tet_list.h"

namespace cautery {

void TetList::grow(std::size_t n) {
    auto bigger = std::make_unique<TetId[]>(n);
    std::copy(begin(), end(), bigger.get());
    heap_ = std::move(bigger);
    capacity_ = static_cast<std::uint32_t>(n);
}

}  // namespace cautery
