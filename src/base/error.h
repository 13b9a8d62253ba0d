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

}  // namespace glint
