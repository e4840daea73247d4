// parse.hpp - parsing of the tool's option values (dims, scalar type, byte order, aspect, vectors).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "byte_order.hpp"
#include "vsh_api.hpp"

namespace vsh {

// Each throws Error(option, "...") naming the option and what is wrong with its value.
std::array<uint32_t, 3> parse_dims(const std::string &text, const std::string &option);  // "256x256x113"
vsh_scalar parse_scalar(const std::string &text, const std::string &option);             // u8 s8 u16 s16
ByteOrder parse_byte_order(const std::string &text, const std::string &option);          // little | big
std::array<double, 3> parse_aspect(const std::string &text, const std::string &option);  // "1:1:2"
std::array<double, 3> parse_vector(const std::string &text, const std::string &option);  // "0.3,0.5,0.81"

} // namespace vsh
