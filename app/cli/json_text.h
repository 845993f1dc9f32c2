#pragma once
// The JSON fieldlab-cli prints: always valid, whatever the text it carries.

#include <nlohmann/json.hpp>

#include <string>

namespace fieldlab::cli {

/// value as JSON text (indent −1: one line). A byte that is not UTF-8 (a command-line argument
/// echoed in "problem") becomes U+FFFD instead of failing the whole output.
inline std::string jsonText(const nlohmann::json &value, int indent = -1)
{
    return value.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

} // namespace fieldlab::cli
