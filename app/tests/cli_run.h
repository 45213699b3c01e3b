// What the tests of the `cautery` command share: run the built binary as a user would (stdout
// and stderr captured, stdin empty), a scratch directory per test, small text helpers.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace cautery::cli_test {

namespace fs = std::filesystem;
using nlohmann::json;

inline const std::string kData = CAUTERY_DATA_DIR;
inline const std::string kMeshes = kData + "/meshes/";

struct Outcome {
    int code = -1;
    std::string out, err;
};

inline std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

//! A scratch directory per test (ctest runs tests in parallel), emptied at the start.
inline fs::path scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    const fs::path dir = fs::path(CAUTERY_TEST_TMP) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

//! Runs `cautery ARGS...` with stdout and stderr captured; stdin is empty.
inline Outcome cautery(const std::vector<std::string>& args) {
    static int counter = 0;  // one per test program: names stay unique
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    const fs::path dir = fs::path(CAUTERY_TEST_TMP) / "runs";
    fs::create_directories(dir);
    const fs::path out = dir / (name + "." + std::to_string(++counter) + ".out");
    const fs::path err = dir / (name + "." + std::to_string(counter) + ".err");
    std::string cmd = quote(CAUTERY_BINARY);
    for (const auto& a : args) {
        cmd += ' ';
        cmd += quote(a);
    }
    cmd += " </dev/null >";
    cmd += quote(out.string());
    cmd += " 2>";
    cmd += quote(err.string());
    const int status = std::system(cmd.c_str());
    Outcome r;
    r.out = slurp(out);
    r.err = slurp(err);
    if (status != -1 && WIFEXITED(status))
        r.code = WEXITSTATUS(status);
    else
        ADD_FAILURE() << "cautery did not exit normally (status " << status << "): " << cmd << "\n"
                      << r.err;
    // A sanitizer report is a failure whatever the exit code says.
    EXPECT_EQ(r.err.find("Sanitizer"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("runtime error:"), std::string::npos) << r.err;
    return r;
}

inline bool contains(const std::string& text, const std::string& what) {
    return text.find(what) != std::string::npos;
}

inline json parse_json(const std::string& text) {
    json j;
    EXPECT_NO_THROW(j = json::parse(text)) << text;
    return j;
}

}  // namespace cautery::cli_test
