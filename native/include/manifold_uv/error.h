#pragma once
/// \file Errors that cross the library's boundary.
#include <stdexcept>
#include <string>
#include <vector>

namespace manifold_uv {

/// Bad user input: a malformed mesh, a bad argument, an unreadable file. The message is a
/// sentence naming what is wrong (which vertex, which edge, what was expected). The command
/// line maps it to exit status 2, Python to ValueError.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "<what>: N (first: i, j, k)" for error messages: a count and the first few offenders.
std::string describe_offenders(const std::vector<long long>& offenders, const std::string& what,
                               std::size_t shown = 5);

}  // namespace manifold_uv
