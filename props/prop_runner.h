// Runs a RapidCheck property as a GoogleTest test with a per-property number of cases, scaled
// for the build: RC_PARAMS (max_success, seed, ...) always wins; otherwise each property's default
// count is multiplied by CAUTERY_PROPS_SCALE (default 1, or 0.25 in sanitizer builds), and the
// seed is fixed (CAUTERY_PROPS_SEED, default 1) so a CI run is reproducible. The seed is printed.
// CAUTERY_PROPS_SMOKE=1 makes every property run its smoke pass instead: a few small cases, so
// that a pass over all of them takes seconds (ctest runs it before the full counts).
#pragma once

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <map>
#include <sstream>
#include <string>

namespace rc::detail {
// Defined in librapidcheck (used by rc::check); not declared in its installed headers.
TestListener& globalTestListener();
}  // namespace rc::detail

namespace cautery::props {

//! The smoke pass: at most this many cases per property, of sizes up to kSmokeSize.
inline constexpr int kSmokeCases = 30;
inline constexpr int kSmokeSize = 50;
//! Is this run the smoke pass (CAUTERY_PROPS_SMOKE set to 1)?
[[nodiscard]] bool smoke_pass();
//! The factor applied to every default case count.
[[nodiscard]] double case_scale();
//! The number of cases a property with default `n` runs (at least 1).
[[nodiscard]] int case_count(int n);
//! The test parameters for a property with default `n` cases (prints the seed once).
[[nodiscard]] rc::detail::TestParams test_params(int n);

//! \brief Counts one event of `kind` in histogram `name`; run_property prints (and clears) the
//! histograms after each property. For distributions over steps, where RC_TAG counts cases.
void count(const std::string& name, const std::string& kind, long n = 1);
void print_counts();

//! \brief Checks `property` (a callable taking generated arguments) with RapidCheck, reporting
//! a failure (the shrunk counterexample) to GoogleTest, and the speed on success.
template <class Property>
void run_property(const std::string& id, int default_cases, Property&& property) {
    const rc::detail::TestParams params = test_params(default_cases);
    rc::detail::TestMetadata metadata;
    metadata.id = id;
    metadata.description = id;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const auto result = rc::detail::checkProperty(
        rc::detail::toProperty(std::forward<Property>(property)), metadata, params,
        rc::detail::globalTestListener(), rc::detail::configuration().reproduce);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    if (result.template is<rc::detail::SuccessResult>()) {
        const auto success = result.template get<rc::detail::SuccessResult>();
        if (!success.distribution.empty()) {
            rc::detail::printResultMessage(result, std::cout);
            std::cout << "\n";
        }
        print_counts();
        std::printf("props: %s: %d cases in %.2f s wall, %.2f s cpu (%.1f cases per cpu second)\n",
                    id.c_str(), success.numSuccess, seconds, cpu,
                    success.numSuccess / (cpu > 0 ? cpu : 1e-9));
    } else {
        std::ostringstream ss;
        rc::detail::printResultMessage(result, ss);
        FAIL() << ss.str() << "\nreplay with RC_PARAMS=\"seed=" << params.seed << "\" (and the "
               << "reproduce= string RapidCheck prints at exit)\n";
    }
}

}  // namespace cautery::props

//! \brief Defines a property as a GoogleTest test with `cases` cases by default.
#define CAUTERY_PROP(Suite, Name, cases, ArgList)                                                \
    void cautery_prop_##Suite##_##Name ArgList;                                                  \
    TEST(Suite, Name) {                                                                          \
        ::cautery::props::run_property(#Suite "/" #Name, cases, &cautery_prop_##Suite##_##Name); \
    }                                                                                            \
    void cautery_prop_##Suite##_##Name ArgList
