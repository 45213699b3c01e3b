// How a failure is said: on stderr for people, and as a JSON error object under --json.
#include "app/exit_codes.h"

#include <iostream>

namespace cautery::app {

namespace {
bool g_json_errors = false;
}  // namespace

void set_json_errors(bool on) { g_json_errors = on; }
bool json_errors() { return g_json_errors; }

nlohmann::json error_json(const std::string& command, const std::string& message, int code,
                          const nlohmann::json& fields) {
    nlohmann::json error = {{"command", command}, {"message", message}, {"exit_code", code}};
    if (fields.is_object())
        for (const auto& [key, value] : fields.items()) error[key] = value;
    return {{"error", error}};
}

void fail(const std::string& command, int code, const std::string& message,
          const nlohmann::json& fields) {
    fail_with(command, code, message, error_json(command, message, code, fields));
}

void fail_with(const std::string& command, int code, const std::string& message,
               const nlohmann::json& document, bool prefixed) {
    std::cout << std::flush;
    if (prefixed) std::cerr << "cautery " << command << ": ";
    std::cerr << message << (!message.empty() && message.back() == '\n' ? "" : "\n");
    if (g_json_errors) std::cout << document.dump(2) << '\n';
    exit_with(code);
}

}  // namespace cautery::app
