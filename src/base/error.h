#pragma once

#include <stdexcept>
#include <string>

namespace glint {

/// The one exception type thrown at glint's boundaries (loading, writing, command line). Its
/// message is a complete one-line diagnostic: "<file>: <where>: <what is wrong>".
class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// A bad command line found only once the scene is known (e.g. a --region outside the frame the
/// camera gives): reported like an Error but with the usage exit code, 2.
class UsageError : public Error {
  public:
    using Error::Error;
};

}  // namespace glint
