#include "props/prop_runner.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace cautery::props {

namespace {

// Whether RC_PARAMS sets `key` (e.g. "max_success"), so that it overrides our defaults.
bool rc_params_set(const char* key) {
    const char* p = std::getenv("RC_PARAMS");
    return p != nullptr && std::string(p).find(key) != std::string::npos;
}

double env_double(const char* name, double fallback) {
    const char* s = std::getenv(name);
    if (s == nullptr || *s == '\0') return fallback;
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s || *end != '\0' || !(v > 0) || !std::isfinite(v))
        throw std::invalid_argument(std::string(name) + "='" + s + "': expected a positive number");
    return v;
}

std::map<std::string, std::map<std::string, long>>& counts() {
    static std::map<std::string, std::map<std::string, long>> c;
    return c;
}

}  // namespace

void count(const std::string& name, const std::string& kind, long n) { counts()[name][kind] += n; }

void print_counts() {
    for (const auto& [name, bins] : counts()) {
        long total = 0;
        for (const auto& [kind, n] : bins) total += n;
        std::printf("  %s (%ld):\n", name.c_str(), total);
        for (const auto& [kind, n] : bins)
            std::printf("    %-36s %7ld  %5.1f%%\n", kind.c_str(), n,
                        100.0 * static_cast<double>(n) / static_cast<double>(total));
    }
    counts().clear();
}

bool smoke_pass() {
    static const bool smoke = [] {
        const char* s = std::getenv("CAUTERY_PROPS_SMOKE");
        if (s == nullptr || *s == '\0' || std::string(s) == "0") return false;
        if (std::string(s) != "1")
            throw std::invalid_argument(std::string("CAUTERY_PROPS_SMOKE='") + s +
                                        "': expected 0 or 1");
        return true;
    }();
    return smoke;
}

double case_scale() {
#ifdef CAUTERY_PROPS_SANITIZED
    constexpr double kDefault = 0.25;  // ASan + UBSan at -O1 run the same cases about 4x slower
#else
    constexpr double kDefault = 1.0;
#endif
    static const double scale = env_double("CAUTERY_PROPS_SCALE", kDefault);
    return scale;
}

int case_count(int n) { return std::max(1, static_cast<int>(std::lround(n * case_scale()))); }

rc::detail::TestParams test_params(int n) {
    rc::detail::TestParams params = rc::detail::configuration().testParams;
    if (!rc_params_set("max_success"))
        params.maxSuccess = smoke_pass() ? std::min(case_count(n), kSmokeCases) : case_count(n);
    if (smoke_pass() && !rc_params_set("max_size")) params.maxSize = kSmokeSize;
    if (!rc_params_set("seed")) {
        static const std::uint64_t seed =
            static_cast<std::uint64_t>(env_double("CAUTERY_PROPS_SEED", 1));
        params.seed = seed;
    }
    static bool printed = false;
    if (!printed) {
        printed = true;
        std::printf(
            "props: seed %llu, case scale %g%s (replay: RC_PARAMS=\"seed=%llu\"; more cases: "
            "RC_PARAMS=\"max_success=N\" or CAUTERY_PROPS_SCALE)\n",
            static_cast<unsigned long long>(params.seed), case_scale(),
            smoke_pass() ? ", smoke pass (CAUTERY_PROPS_SMOKE=1)" : "",
            static_cast<unsigned long long>(params.seed));
    }
    return params;
}

}  // namespace cautery::props
