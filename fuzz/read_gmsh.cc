// Fuzz target: the Gmsh reader (legacy $NOD/$ELM, 2.2 and 4.1, ASCII and binary) on arbitrary
// bytes, then a Gmsh writer (2.2 or 4.1, ASCII or binary in either byte order, chosen by the
// input's size) and the reader again on whatever it accepted.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "fuzz/reader_checks.h"
#include "io/gmsh.h"

namespace {

// Whether each entity of `m` holds tets of one label only (then Gmsh 4.1 keeps the entities).
bool one_label_per_entity(const cautery::MeshData& m) {
    std::map<std::int32_t, std::int32_t> label_of;
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
        const auto [physical, entity] = cautery::gmsh_tags(m, t);
        if (label_of.emplace(entity, physical).first->second != physical) return false;
    }
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace cautery;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ReadResult r;
    if (!fuzz::read_input(
            "read_gmsh", read_gmsh, "msh", text,
            {"gmsh-legacy", "gmsh-2.2", "gmsh-2.2-binary", "gmsh-4.1", "gmsh-4.1-binary"}, r))
        return 0;

    static constexpr GmshWriteOptions kVariants[] = {{GmshWriteOptions::Version::k22, false, false},
                                                     {GmshWriteOptions::Version::k22, true, false},
                                                     {GmshWriteOptions::Version::k22, true, true},
                                                     {GmshWriteOptions::Version::k41, false, false},
                                                     {GmshWriteOptions::Version::k41, true, false},
                                                     {GmshWriteOptions::Version::k41, true, true}};
    const GmshWriteOptions& o = kVariants[size % std::size(kVariants)];
    const std::string how = std::string("to_gmsh ") +
                            (o.version == GmshWriteOptions::Version::k41 ? "4.1" : "2.2") +
                            (o.binary ? (o.big_endian ? " binary BE" : " binary LE") : "");
    // 4.1 splits an entity that holds several labels (and gives the parts new tags).
    const bool split = o.version == GmshWriteOptions::Version::k41 && !one_label_per_entity(r.mesh);
    fuzz::check_reads_back(
        "read_gmsh", read_gmsh, "msh", how, to_gmsh(r.mesh, o), r.mesh, false,
        split ? fuzz::EntitiesKept::kNotCompared : fuzz::EntitiesKept::kLabelsStandIn);
    return 0;
}
