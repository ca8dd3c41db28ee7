// Keys for "is this the same input?": a 64-bit FNV-1a hash (16 hex digits) of bytes. Not a
// cryptographic hash: it tells an edited input from an unchanged one.
#pragma once
#include <string>

namespace zg::report {

std::string fnv1a_hex(const std::string& bytes);
// A file's bytes ("" when it cannot be read).
std::string file_bytes(const std::string& path);

}  // namespace zg::report
